#include "parse/parser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace bondc {
namespace {

using ast::Expr;
using ast::ExprPtr;
using ast::UnitExpr;
using ast::UnitExprPtr;

class Parser {
 public:
  Parser(const SourceManager& sources, FileId file, DiagnosticEngine& diags, const ParseLimits& limits)
      : lexer_(sources, file, diags), diags_(diags), limits_(limits) {
    tok_ = lexer_.next();
  }

  ast::Module parse_file(FileId file) {
    ast::Module& module = module_;
    module.file = file;
    while (!tok_.is(TokenKind::kEnd) && !diags_.limit_reached()) {
      panic_ = false;
      if (tok_.is_identifier("import")) {
        parse_import(module);
      } else if (tok_.is_identifier("model")) {
        parse_model(module);
      } else {
        diags_.error("expected-declaration", tok_.range,
                     "expected 'model' or 'import' at top level, found " + describe(tok_));
        skip_top_level();
      }
    }
    return std::move(module_);
  }

 private:
  // --- token helpers -------------------------------------------------------
  void advance() {
    prev_ = tok_;
    do tok_ = lexer_.next();
    while (tok_.is(TokenKind::kInvalid) && !diags_.limit_reached());
  }

  static std::string describe(const Token& t) {
    switch (t.kind) {
      case TokenKind::kIdentifier:
      case TokenKind::kNumber: return "'" + std::string(t.text.substr(0, 40)) + "'";
      case TokenKind::kString: return "a string";
      default: return token_kind_name(t.kind);
    }
  }

  bool accept(TokenKind k) {
    if (!tok_.is(k)) return false;
    advance();
    return true;
  }

  // Reports "expected X" once per member (further errors in the same member
  // are cascades and would only add noise).
  bool expect(TokenKind k, const char* context) {
    if (accept(k)) return true;
    fail(std::string("expected ") + token_kind_name(k) + " " + context + ", found " + describe(tok_));
    return false;
  }

  void fail(const std::string& message, const char* code = "syntax-error") {
    if (panic_) return;
    panic_ = true;
    SourceRange where = tok_.range;
    if (tok_.is(TokenKind::kEnd) && prev_.range.valid()) where = prev_.range;
    diags_.error(code, where, message);
  }

  // Skips to just after the next ';' at the current brace level, or to a '}'
  // that closes it (left in place). Iterative, so deep braces cost nothing.
  void sync_member() {
    int depth = 0;
    while (!tok_.is(TokenKind::kEnd)) {
      if (tok_.is(TokenKind::kLBrace)) ++depth;
      if (tok_.is(TokenKind::kRBrace)) {
        if (depth == 0) return;
        --depth;
        if (depth == 0) {
          advance();
          return;
        }
      }
      if (tok_.is(TokenKind::kSemicolon) && depth == 0) {
        advance();
        return;
      }
      advance();
    }
  }

  void skip_top_level() {
    while (!tok_.is(TokenKind::kEnd) && !tok_.is_identifier("model") && !tok_.is_identifier("import"))
      advance();
  }

  ast::Name take_name(const char* context) {
    ast::Name n;
    if (tok_.is(TokenKind::kIdentifier)) {
      n.text = std::string(tok_.text);
      n.range = tok_.range;
      advance();
    } else {
      fail(std::string("expected a name ") + context + ", found " + describe(tok_));
    }
    return n;
  }

  SourceRange from(SourceRange begin) const { return SourceRange::join(begin, prev_.range); }

  // --- top level -------------------------------------------------------------
  void parse_import(ast::Module& module) {
    advance();
    if (!tok_.is(TokenKind::kString)) {
      fail("expected a quoted file name after 'import', found " + describe(tok_));
      sync_member();
      return;
    }
    if (tok_.malformed) {  // already reported by the lexer; do not chase the file
      panic_ = true;
      sync_member();
      return;
    }
    ast::Import imp{std::string(tok_.text), tok_.range};
    advance();
    if (!expect(TokenKind::kSemicolon, "after import")) sync_member();
    module.imports.push_back(std::move(imp));
  }

  void parse_model(ast::Module& module) {
    ast::Model model;
    SourceRange begin = tok_.range;
    advance();
    model.name = take_name("after 'model'");
    if (panic_ || !expect(TokenKind::kLBrace, "to open the model body")) {
      skip_top_level();
      return;
    }
    while (!tok_.is(TokenKind::kRBrace) && !tok_.is(TokenKind::kEnd) && !diags_.limit_reached()) {
      panic_ = false;
      parse_member(model);
      if (panic_) sync_member();
    }
    if (tok_.is(TokenKind::kEnd)) {
      panic_ = false;
      diags_.error("syntax-error", tok_.range, "expected '}' at end of model")
          .note(model.name.range, "to match this model '" + model.name.text + "'");
    } else {
      advance();
    }
    model.range = from(begin);
    // Growth by doubling leaves up to half of each list unused; the lists
    // stay until elaboration has built the IR, at the front end's peak.
    model.declarations.shrink_to_fit();
    model.bonds.shrink_to_fit();
    module.models.push_back(std::move(model));
  }

  void parse_member(ast::Model& model) {
    if (tok_.is_identifier("param")) return parse_param(model);
    if (tok_.is_identifier("input")) return parse_input(model);
    if (tok_.is_identifier("port")) return parse_port(model);
    if (tok_.is_identifier("bond")) return parse_bond(model);
    if (tok_.is_identifier("robot")) return parse_robot(model);
    if (tok_.is_identifier("guard")) return parse_guard(model);
    if (tok_.is_identifier("model")) {
      fail("models cannot be nested; close the enclosing model with '}' first");
      return;
    }
    if (tok_.is(TokenKind::kIdentifier) ||
        (tok_.is(TokenKind::kNumber) && (tok_.text == "0" || tok_.text == "1")))
      return parse_declaration(model);
    fail("expected a declaration (param, input, port, an element, a submodel instance or bond), found " +
         describe(tok_));
  }

  std::optional<int> parse_dims(SourceRange& range) {
    if (!tok_.is(TokenKind::kLBracket)) return std::nullopt;
    SourceRange begin = tok_.range;
    advance();
    std::optional<int> dim;
    if (tok_.is(TokenKind::kNumber)) {
      int value = 0;
      auto [ptr, ec] = std::from_chars(tok_.text.data(), tok_.text.data() + tok_.text.size(), value);
      if (ec != std::errc() || ptr != tok_.text.data() + tok_.text.size() || value < 1 ||
          value > limits_.max_dimension) {
        fail("dimension must be an integer from 1 to " + std::to_string(limits_.max_dimension) +
                 ", found " + describe(tok_),
             "bad-dimension");
        return std::nullopt;
      }
      dim = value;
      advance();
    } else {
      fail("expected an integer dimension, found " + describe(tok_), "bad-dimension");
      return std::nullopt;
    }
    expect(TokenKind::kRBracket, "after the dimension");
    range = from(begin);
    return dim;
  }

  void parse_param(ast::Model& model) {
    ast::Param p;
    SourceRange begin = tok_.range;
    advance();
    p.name = take_name("after 'param'");
    if (!panic_ && expect(TokenKind::kColon, "before the parameter's unit")) p.unit = parse_unit();
    if (!panic_ && expect(TokenKind::kEqual, "before the parameter's default value")) p.value = parse_expr();
    if (!panic_ && tok_.is_identifier("in")) {
      advance();
      if (expect(TokenKind::kLBracket, "to open the parameter range")) {
        p.lower = parse_expr();
        if (!panic_ && expect(TokenKind::kComma, "between the range bounds")) p.upper = parse_expr();
        if (!panic_) expect(TokenKind::kRBracket, "to close the parameter range");
      }
    }
    if (!panic_) expect(TokenKind::kSemicolon, "after the parameter");
    p.range = from(begin);
    if (!panic_) model.params.push_back(std::move(p));
  }

  void parse_input(ast::Model& model) {
    ast::Input in;
    SourceRange begin = tok_.range;
    advance();
    in.name = take_name("after 'input'");
    if (!panic_ && expect(TokenKind::kColon, "before the input's unit")) in.unit = parse_unit();
    if (!panic_) expect(TokenKind::kSemicolon, "after the input");
    in.range = from(begin);
    if (!panic_) model.inputs.push_back(std::move(in));
  }

  void parse_port(ast::Model& model) {
    ast::Port port;
    SourceRange begin = tok_.range;
    advance();
    port.name = take_name("after 'port'");
    SourceRange dim_range;
    if (!panic_) port.dim = parse_dims(dim_range);
    if (!panic_ && accept(TokenKind::kColon)) {
      if (tok_.is_identifier("effort_in")) {
        port.causality = ast::PortCausality::kEffortIn;
        advance();
      } else if (tok_.is_identifier("flow_in")) {
        port.causality = ast::PortCausality::kFlowIn;
        advance();
      } else {
        fail("expected 'effort_in' or 'flow_in' after ':', found " + describe(tok_));
      }
    }
    if (!panic_) expect(TokenKind::kSemicolon, "after the port");
    port.range = from(begin);
    if (!panic_) model.ports.push_back(std::move(port));
  }

  // Parses `{ field... }` (current token '{'). A bad field is reported and
  // skipped, and the others are still parsed; returns false if any was bad
  // (the caller then drops the declaration, which is complete nonetheless).
  bool parse_fields(std::vector<ast::Field>& fields) {
    SourceRange open = tok_.range;
    advance();
    bool ok = true;
    while (!tok_.is(TokenKind::kRBrace) && !tok_.is(TokenKind::kEnd) && !diags_.limit_reached()) {
      ast::Field f;
      SourceRange begin = tok_.range;
      if (tok_.is_identifier("state")) {
        advance();
        f.is_state = true;
        f.name = take_name("after 'state'");
        if (!panic_ && expect(TokenKind::kColon, "before the state's unit")) f.unit = parse_unit();
        if (!panic_ && accept(TokenKind::kEqual)) f.value = parse_expr();
      } else {
        f.name = take_name("for a field (e.g. 'H = ...' or 'state x: m')");
        if (!panic_ && expect(TokenKind::kEqual, "after the field name")) f.value = parse_expr();
      }
      if (!panic_) expect(TokenKind::kSemicolon, "after the field");
      f.range = from(begin);
      if (panic_) {
        ok = false;
        panic_ = false;
        sync_field();
        continue;
      }
      fields.push_back(std::move(f));
    }
    if (tok_.is(TokenKind::kEnd)) {
      diags_.error("syntax-error", tok_.range, "expected '}' to close the body")
          .note(open, "the body opens here");
      panic_ = true;
      return false;
    }
    advance();
    return ok;
  }

  // Skips to the next field of a body: past a ';', or up to the '}' that
  // closes the body.
  void sync_field() {
    int depth = 0;
    while (!tok_.is(TokenKind::kEnd)) {
      if (tok_.is(TokenKind::kLBrace)) ++depth;
      if (tok_.is(TokenKind::kRBrace)) {
        if (depth == 0) return;
        --depth;
      }
      if (tok_.is(TokenKind::kSemicolon) && depth == 0) {
        advance();
        return;
      }
      advance();
    }
  }

  void parse_declaration(ast::Model& model) {
    ast::Declaration d;
    SourceRange begin = tok_.range;
    d.type = {std::string(tok_.text), tok_.range};
    advance();
    d.name = take_name(("after '" + d.type.text + "'").c_str());
    if (!panic_) d.dim = parse_dims(d.dim_range);
    if (!panic_) {
      if (tok_.is(TokenKind::kLBrace)) {
        bool ok = parse_fields(d.fields);
        if (!panic_) accept(TokenKind::kSemicolon);  // an optional ';' after the body
        if (!ok) return;
      } else {
        expect(TokenKind::kSemicolon, "or '{' after the declaration");
      }
    }
    d.range = from(begin);
    if (!panic_) model.declarations.push_back(std::move(d));
  }

  ast::Endpoint parse_endpoint() {
    ast::Endpoint e;
    SourceRange begin = tok_.range;
    e.node = take_name("for a bond end");
    if (!panic_ && accept(TokenKind::kDot)) {
      if (tok_.is_identifier("frame")) {
        SourceRange frame_begin = tok_.range;
        advance();
        e.port = {"frame", frame_begin};
        if (expect(TokenKind::kLParen, "after 'frame'")) {
          e.frame = std::make_unique<ast::Frame>();
          ast::Frame& frame = *e.frame;
          if (tok_.is(TokenKind::kString)) {
            frame.link = std::string(tok_.text);
            advance();
          } else {
            fail("expected a quoted link or frame name, found " + describe(tok_));
          }
          // frame("LINK" [, offset] [, via = JUNCTION])
          while (!panic_ && accept(TokenKind::kComma)) {
            if (tok_.is_identifier("via")) {
              advance();
              if (expect(TokenKind::kEqual, "after 'via'")) frame.via = take_name("after 'via ='");
            } else if (!frame.offset && frame.via.text.empty()) {
              frame.offset = parse_expr();
            } else {
              fail("expected 'via = JUNCTION' or ')' in frame(...), found " + describe(tok_));
            }
          }
          if (!panic_) expect(TokenKind::kRParen, "to close frame(...)");
        }
      } else {
        e.port = take_name("after '.'");
      }
    }
    e.range = from(begin);
    return e;
  }

  void parse_bond(ast::Model& model) {
    ast::Bond b;
    b.chain.reserve(2);  // nearly every bond is a single hop
    SourceRange begin = tok_.range;
    advance();
    // `bond NAME: a -> b;` names the bond.
    if (tok_.is(TokenKind::kIdentifier)) {
      ast::Endpoint e = parse_endpoint();
      if (!panic_ && e.port.text.empty() && accept(TokenKind::kColon)) {
        b.name = e.node;
        b.chain.push_back(parse_endpoint());
      } else {
        b.chain.push_back(std::move(e));
      }
    } else {
      b.chain.push_back(parse_endpoint());
    }
    while (!panic_ && accept(TokenKind::kArrow)) b.chain.push_back(parse_endpoint());
    if (!panic_ && b.chain.size() < 2) fail("expected '->' between the two ends of the bond, found " + describe(tok_));
    if (!panic_ && !b.name.text.empty() && b.chain.size() > 2) {
      diags_.error("named-bond-chain", b.name.range,
                   "a named bond connects exactly two ends; this chain has " +
                       std::to_string(b.chain.size() - 1) + " hops")
          .note("split the chain into single bonds, or drop the name");
    }
    if (!panic_) expect(TokenKind::kSemicolon, "after the bond");
    b.range = from(begin);
    if (!panic_) model.bonds.push_back(std::move(b));
  }

  void parse_robot(ast::Model& model) {
    ast::Robot r;
    SourceRange begin = tok_.range;
    advance();
    r.name = take_name("after 'robot'");
    if (!panic_) expect(TokenKind::kEqual, "after the robot's name");
    if (!panic_ && !tok_.is_identifier("urdf")) fail("expected 'urdf(\"file.urdf\")', found " + describe(tok_));
    if (!panic_) advance();
    if (!panic_) expect(TokenKind::kLParen, "after 'urdf'");
    if (!panic_) {
      if (tok_.is(TokenKind::kString)) {
        r.urdf_path = std::string(tok_.text);
        r.path_range = tok_.range;
        advance();
      } else {
        fail("expected a quoted URDF file name, found " + describe(tok_));
      }
    }
    if (!panic_) expect(TokenKind::kRParen, "to close urdf(...)");
    if (!panic_) {
      if (tok_.is(TokenKind::kLBrace)) {
        bool ok = parse_fields(r.fields);
        if (!panic_) accept(TokenKind::kSemicolon);
        if (!ok) return;
      } else {
        expect(TokenKind::kSemicolon, "after the robot");
      }
    }
    r.range = from(begin);
    if (!panic_) model.robots.push_back(std::move(r));
  }

  void parse_guard(ast::Model& model) {
    ast::Guard g;
    SourceRange begin = tok_.range;
    advance();
    g.kind = take_name("for the guard kind (e.g. 'tank')");
    if (!panic_) g.name = take_name("for the guard");
    if (!panic_) {
      if (tok_.is(TokenKind::kLBrace)) {
        bool ok = parse_fields(g.fields);
        if (!panic_) accept(TokenKind::kSemicolon);
        if (!ok) return;
      } else {
        fail("expected '{' after the guard's name, found " + describe(tok_));
      }
    }
    g.range = from(begin);
    if (!panic_) model.guards.push_back(std::move(g));
  }

  // --- units -----------------------------------------------------------------
  UnitExprPtr parse_unit() {
    UnitExprPtr lhs = parse_unit_factor();
    int factors = 1;
    while (!panic_ && (tok_.is(TokenKind::kStar) || tok_.is(TokenKind::kSlash))) {
      if (++factors > limits_.max_nesting) {
        fail("unit has too many factors (limit " + std::to_string(limits_.max_nesting) + ")", "nesting-limit");
        break;
      }
      bool mul = tok_.is(TokenKind::kStar);
      advance();
      auto node = module_.arena.make<UnitExpr>();
      node->kind = mul ? UnitExpr::Kind::kMul : UnitExpr::Kind::kDiv;
      node->rhs = parse_unit_factor();
      node->range = SourceRange::join(lhs->range, prev_.range);
      node->lhs = lhs;
      lhs = node;
    }
    return lhs;
  }

  UnitExprPtr parse_unit_factor() {
    auto node = module_.arena.make<UnitExpr>();
    node->range = tok_.range;
    if (++depth_ > limits_.max_nesting) {
      fail("unit nested too deeply (limit " + std::to_string(limits_.max_nesting) + ")", "nesting-limit");
      --depth_;
      return node;
    }
    if (tok_.is(TokenKind::kIdentifier)) {
      node->kind = UnitExpr::Kind::kSymbol;
      node->symbol = tok_.text;
      advance();
    } else if (tok_.is(TokenKind::kNumber) && tok_.text == "1") {
      node->kind = UnitExpr::Kind::kOne;
      advance();
    } else if (accept(TokenKind::kLParen)) {
      node = parse_unit();
      expect(TokenKind::kRParen, "to close the unit");
    } else {
      fail("expected a unit (e.g. N/m, kg*m^2, 1), found " + describe(tok_));
    }
    if (!panic_ && accept(TokenKind::kCaret)) {
      bool negative = accept(TokenKind::kMinus);
      int value = 0;
      if (tok_.is(TokenKind::kNumber)) {
        auto [ptr, ec] = std::from_chars(tok_.text.data(), tok_.text.data() + tok_.text.size(), value);
        if (ec != std::errc() || ptr != tok_.text.data() + tok_.text.size() || value > 64) {
          fail("unit exponent must be an integer up to 64, found " + describe(tok_));
        }
        advance();
      } else {
        fail("expected an integer exponent after '^', found " + describe(tok_));
      }
      auto pow = module_.arena.make<UnitExpr>();
      pow->kind = UnitExpr::Kind::kPow;
      pow->power = Rational::of(negative ? -value : value);
      pow->range = SourceRange::join(node->range, prev_.range);
      pow->lhs = node;
      node = pow;
    }
    --depth_;
    return node;
  }

  // --- expressions ------------------------------------------------------------
  ExprPtr error_expr() {
    auto e = module_.arena.make<Expr>();
    e->range = tok_.range;
    return e;
  }

  // Guards every recursive production; past the limit the member is abandoned.
  struct DepthGuard {
    Parser& p;
    bool ok;
    explicit DepthGuard(Parser& parser) : p(parser), ok(++parser.depth_ <= parser.limits_.max_nesting) {
      if (!ok)
        p.fail("expression nested too deeply (limit " + std::to_string(p.limits_.max_nesting) + ")",
               "nesting-limit");
    }
    ~DepthGuard() { --p.depth_; }
  };

  // Every tree node passes through here: its height is bounded so that no
  // later (recursive) pass over the tree, nor its destructor, can run out of
  // stack, even for a flat chain such as a+a+...+a.
  ExprPtr finish(ExprPtr e) {
    int height = 0;
    for (const Expr* a : e->args) height = std::max(height, a->height);
    e->height = height + 1;
    if (e->height > limits_.max_nesting) {
      fail("expression nested too deeply (limit " + std::to_string(limits_.max_nesting) + " levels)",
           "nesting-limit");
      e->args = {};  // the subtrees are each within the limit
      e->kind = Expr::Kind::kError;
      e->height = 1;
    }
    return e;
  }

  ExprPtr binary(char op, ExprPtr lhs, ExprPtr rhs) {
    auto e = module_.arena.make<Expr>();
    e->kind = Expr::Kind::kBinary;
    e->op = op;
    e->range = SourceRange::join(lhs->range, rhs->range);
    e->args = operands({lhs, rhs});
    return finish(e);
  }

  // One left-associative precedence level: operand { (a | b) operand }.
  // A short chain folds to the left as written; a long one (a sum of many
  // terms) is built as a balanced tree, so that its height, which bounds
  // the recursion of every later pass, grows with log n and a flat sum is
  // not mistaken for deep nesting.
  ExprPtr left_assoc(ExprPtr (Parser::*operand)(), TokenKind a, TokenKind b) {
    std::vector<std::pair<char, ExprPtr>> chain = {{0, (this->*operand)()}};
    while (!panic_ && (tok_.is(a) || tok_.is(b))) {
      char op = tok_.text[0];
      advance();
      chain.emplace_back(op, (this->*operand)());
    }
    if (chain.size() <= kBalancedChain) {
      ExprPtr lhs = chain[0].second;
      for (std::size_t i = 1; i < chain.size(); ++i) lhs = binary(chain[i].first, lhs, chain[i].second);
      return lhs;
    }
    return balanced(chain, 0, chain.size(), false);
  }
  static constexpr std::size_t kBalancedChain = 16;

  // Terms [l, r) of `chain` as a balanced tree; term l counts positively
  // (its operator is dropped) and `flip` inverts the operators of the rest:
  // a - (b + c) for the terms a, -b, -c.
  ExprPtr balanced(const std::vector<std::pair<char, ExprPtr>>& chain, std::size_t l, std::size_t r, bool flip) {
    if (r - l == 1) return chain[l].second;
    auto inverse = [](char op) { return op == '+' ? '-' : op == '-' ? '+' : op == '*' ? '/' : '*'; };
    std::size_t m = l + (r - l) / 2;
    char op = flip ? inverse(chain[m].first) : chain[m].first;
    ExprPtr lhs = balanced(chain, l, m, flip);
    return binary(op, lhs, balanced(chain, m, r, flip != (op == '-' || op == '/')));
  }

  ExprPtr parse_expr() { return left_assoc(&Parser::parse_term, TokenKind::kPlus, TokenKind::kMinus); }
  ExprPtr parse_term() { return left_assoc(&Parser::parse_unary, TokenKind::kStar, TokenKind::kSlash); }

  ExprPtr parse_unary() {
    DepthGuard guard(*this);
    if (!guard.ok) return error_expr();
    if (tok_.is(TokenKind::kMinus) || tok_.is(TokenKind::kPlus)) {
      auto e = module_.arena.make<Expr>();
      e->kind = Expr::Kind::kUnary;
      e->op = tok_.text[0];
      SourceRange begin = tok_.range;
      advance();
      e->args = operands({parse_unary()});
      e->range = SourceRange::join(begin, e->args[0]->range);
      return finish(e);
    }
    return parse_power();
  }

  ExprPtr parse_power() {
    ExprPtr base = parse_postfix();
    if (!panic_ && accept(TokenKind::kCaret)) return binary('^', base, parse_unary());
    return base;
  }

  ExprPtr parse_postfix() {
    ExprPtr e = parse_primary();
    while (!panic_ && tok_.is(TokenKind::kLBracket)) {
      advance();
      auto index = module_.arena.make<Expr>();
      index->kind = Expr::Kind::kIndex;
      index->args = operands({e, parse_expr()});
      expect(TokenKind::kRBracket, "to close the index");
      index->range = SourceRange::join(index->args[0]->range, prev_.range);
      e = finish(index);
    }
    return e;
  }

  std::span<Expr* const> parse_list(TokenKind close, const char* what) {
    std::vector<ExprPtr> items;
    if (accept(close)) return {};
    do items.push_back(parse_expr());
    while (!panic_ && accept(TokenKind::kComma));
    if (!panic_) expect(close, what);
    return operands(items);
  }

  ExprPtr parse_primary() {
    DepthGuard guard(*this);
    if (!guard.ok) return error_expr();
    auto e = module_.arena.make<Expr>();
    SourceRange begin = tok_.range;
    if (tok_.is(TokenKind::kNumber)) {
      e->kind = Expr::Kind::kNumber;
      auto [ptr, ec] = std::from_chars(tok_.text.data(), tok_.text.data() + tok_.text.size(), e->number);
      if (ec != std::errc() || !std::isfinite(e->number)) {
        diags_.error("bad-number", tok_.range, "number " + describe(tok_) + " is out of range");
        e->kind = Expr::Kind::kError;
      }
      e->range = tok_.range;
      advance();
      return e;
    }
    if (tok_.is(TokenKind::kIdentifier)) {
      e->name = tok_.text;
      e->kind = Expr::Kind::kName;
      advance();
      if (accept(TokenKind::kDot)) {
        e->kind = Expr::Kind::kMember;
        if (tok_.is(TokenKind::kIdentifier)) e->member = tok_.text;
        take_name("after '.'");
      } else if (accept(TokenKind::kLParen)) {
        e->kind = Expr::Kind::kCall;
        e->args = parse_list(TokenKind::kRParen, "to close the call");
      }
      e->range = from(begin);
      return finish(e);
    }
    if (accept(TokenKind::kLParen)) {
      ExprPtr inner = parse_expr();
      if (!panic_) expect(TokenKind::kRParen, "to close the parenthesis");
      return inner;
    }
    if (accept(TokenKind::kLBracket)) {
      e->kind = Expr::Kind::kList;
      e->args = parse_list(TokenKind::kRBracket, "to close the list");
      e->range = from(begin);
      return finish(e);
    }
    fail("expected an expression, found " + describe(tok_));
    e->range = tok_.range;
    return e;
  }

  // The children of a node, copied into the arena.
  std::span<Expr* const> operands(std::span<Expr* const> items) {
    return module_.arena.copy<Expr*>(items);
  }
  std::span<Expr* const> operands(std::initializer_list<Expr*> items) {
    return operands(std::span<Expr* const>(items.begin(), items.size()));
  }

  Lexer lexer_;
  ast::Module module_;
  DiagnosticEngine& diags_;
  ParseLimits limits_;
  Token tok_, prev_;
  bool panic_ = false;
  int depth_ = 0;
};

}  // namespace

ast::Module parse_module(const SourceManager& sources, FileId file, DiagnosticEngine& diags,
                         const ParseLimits& limits) {
  Parser parser(sources, file, diags, limits);
  return parser.parse_file(file);
}

}  // namespace bondc
