#include "rtcheck/graph_builder.h"

#include <filesystem>
#include <vector>

#include <clang/AST/DeclCXX.h>
#include <clang/AST/DeclTemplate.h>
#include <clang/AST/ExprCXX.h>
#include <clang/AST/ExprConcepts.h>
#include <clang/AST/StmtCXX.h>
#include <clang/Basic/Builtins.h>
#include <clang/Basic/SourceManager.h>
#include <llvm/Support/raw_ostream.h>

#include "rtcheck/rules.h"

namespace bondc::rtcheck {

namespace fs = std::filesystem;
using namespace clang;

Location Locator::operator()(SourceLocation loc) {
  PresumedLoc p = sm_.getPresumedLoc(sm_.getExpansionLoc(loc));
  if (p.isInvalid()) return {"<unknown>", 0, 0};
  auto [it, fresh] = printed_.try_emplace(p.getFilename());
  if (fresh) {
    std::error_code ec;
    fs::path file = fs::absolute(p.getFilename(), ec).lexically_normal();
    fs::path relative = file.lexically_relative(fs::current_path(ec));
    bool below = !relative.empty() && *relative.begin() != "..";
    it->second = below ? relative.string() : file.string();
  }
  return {it->second, p.getLine(), p.getColumn()};
}

bool Locator::user_code(SourceLocation loc) const { return !sm_.isInSystemHeader(sm_.getExpansionLoc(loc)); }

std::string plain_name(const NamedDecl& decl) {
  std::vector<std::string> parts{decl.getNameAsString()};
  for (const DeclContext* dc = decl.getDeclContext(); dc; dc = dc->getParent()) {
    if (const auto* ns = dyn_cast<NamespaceDecl>(dc)) {
      if (!ns->isInline() && !ns->isAnonymousNamespace()) parts.push_back(ns->getNameAsString());
    } else if (const auto* record = dyn_cast<RecordDecl>(dc)) {
      if (record->getIdentifier()) parts.push_back(record->getNameAsString());
    } else if (const auto* f = dyn_cast<FunctionDecl>(dc)) {
      parts.push_back(f->getNameAsString());
    }
  }
  std::string name;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) name += (name.empty() ? "" : "::") + *it;
  return name;
}

namespace {

// The class a type names once references, pointers and arrays are peeled.
const CXXRecordDecl* record_of(QualType t) {
  t = t.getNonReferenceType();
  while (t->isPointerType() || t->isArrayType())
    t = t->isPointerType() ? t->getPointeeType() : QualType(t->getPointeeOrArrayElementType(), 0);
  return t->getAsCXXRecordDecl();
}

Callee callee_of(const FunctionDecl& f) {
  Callee c{plain_name(f), "", {}};
  if (const auto* record = dyn_cast<CXXRecordDecl>(f.getDeclContext())) c.record = plain_name(*record);
  for (const ParmVarDecl* p : f.parameters())
    if (const CXXRecordDecl* r = record_of(p->getType())) c.parameter_records.push_back(plain_name(*r));
  return c;
}

// Eigen::Matrix and Eigen::Array whose maximum size is not fixed: they keep
// their coefficients on the heap.
bool is_dynamic_eigen(QualType t) {
  const auto* spec = dyn_cast_or_null<ClassTemplateSpecializationDecl>(t->getAsCXXRecordDecl());
  if (!spec) return false;
  std::string name = plain_name(*spec);
  if (name != "Eigen::Matrix" && name != "Eigen::Array") return false;
  const TemplateArgumentList& args = spec->getTemplateArgs();
  if (args.size() < 6) return false;
  for (unsigned i : {4u, 5u})
    if (args[i].getKind() == TemplateArgument::Integral && args[i].getAsIntegral() == -1) return true;
  return false;
}

bool is_allocation_operator(const FunctionDecl& f) {
  switch (f.getOverloadedOperator()) {
    case OO_New:
    case OO_Array_New:
    case OO_Delete:
    case OO_Array_Delete: return true;
    default: return false;
  }
}

}  // namespace

GraphBuilder::GraphBuilder(ASTContext& context, Locator& locate) : context_(context), locate_(locate) {}

void GraphBuilder::add_entry(const FunctionDecl& function) {
  const FunctionDecl* definition = nullptr;
  if (!function.hasBody(definition)) return;
  int id = node(*definition);
  for (int e : graph_.entries)
    if (e == id) return;
  graph_.entries.push_back(id);
}

CallGraph GraphBuilder::build() {
  // Breadth first, so functions are numbered in the order they are reached.
  for (std::size_t next = 0; next < pending_.size(); ++next) {
    current_ = ids_.at(pending_[next]->getCanonicalDecl());
    walk_function(*pending_[next]);
  }
  return std::move(graph_);
}

int GraphBuilder::node(const FunctionDecl& definition) {
  auto [it, fresh] = ids_.try_emplace(definition.getCanonicalDecl(), static_cast<int>(graph_.functions.size()));
  if (fresh) {
    graph_.functions.push_back(
        {display_name(definition), locate_(definition.getLocation()), locate_.user_code(definition.getLocation())});
    pending_.push_back(&definition);
  }
  return it->second;
}

// Lambdas print as "(lambda)": their default names hold absolute paths.
PrintingPolicy GraphBuilder::policy() const {
  PrintingPolicy policy(context_.getLangOpts());
  policy.SuppressUnwrittenScope = true;
  policy.AnonymousTagLocations = false;
  return policy;
}

std::string GraphBuilder::display_name(const FunctionDecl& f) const {
  std::string text;
  llvm::raw_string_ostream out(text);
  f.printQualifiedName(out, policy());
  return out.str();
}

std::string GraphBuilder::type_name(QualType t) const {
  return t.getCanonicalType().getUnqualifiedType().getAsString(policy());
}

void GraphBuilder::hazard(Category c, std::string what, std::string label, SourceLocation where) {
  graph_.hazards.push_back({current_, c, std::move(what), std::move(label), locate_(where)});
}

void GraphBuilder::walk_function(const FunctionDecl& definition) {
  if (const auto* ctor = dyn_cast<CXXConstructorDecl>(&definition))
    for (const CXXCtorInitializer* init : ctor->inits()) walk(init->getInit());
  walk(definition.getBody());
  // A destructor ends its members' and bases' lifetimes after its body.
  if (const auto* dtor = dyn_cast<CXXDestructorDecl>(&definition)) {
    const CXXRecordDecl* record = dtor->getParent();
    for (const FieldDecl* field : record->fields()) destroy(field->getType(), dtor->getLocation());
    for (const CXXBaseSpecifier& base : record->bases()) destroy(base.getType(), dtor->getLocation());
  }
}

void GraphBuilder::destroy(QualType type, SourceLocation where) {
  const CXXRecordDecl* record = context_.getBaseElementType(type)->getAsCXXRecordDecl();
  if (!record || !record->hasDefinition() || record->hasTrivialDestructor()) return;
  if (const CXXDestructorDecl* dtor = record->getDestructor()) call(*dtor, where);
}

void GraphBuilder::walk(const Stmt* s) {
  if (!s) return;
  // Code that is never run: unevaluated operands and constant expressions.
  if (isa<UnaryExprOrTypeTraitExpr, CXXNoexceptExpr, ConstantExpr, RequiresExpr, ConceptSpecializationExpr,
          TypeTraitExpr, OpaqueValueExpr>(s))
    return;
  if (const auto* typeid_expr = dyn_cast<CXXTypeidExpr>(s); typeid_expr && !typeid_expr->isPotentiallyEvaluated())
    return;
  // Creating a lambda runs its captures' initialisers, not its body.
  if (const auto* lambda = dyn_cast<LambdaExpr>(s)) {
    for (const Expr* init : lambda->capture_inits()) walk(init);
    return;
  }
  if (const auto* if_stmt = dyn_cast<IfStmt>(s); if_stmt && if_stmt->isConstexpr()) {
    walk(if_stmt->getInit());
    if (auto taken = if_stmt->getNondiscardedCase(context_)) walk(*taken);
    return;
  }
  if (const auto* decls = dyn_cast<DeclStmt>(s)) {
    for (const Decl* d : decls->decls())
      if (const auto* var = dyn_cast<VarDecl>(d)) on_var(*var);
    return;
  }
  // Default arguments and member initialisers are not children of their use.
  if (const auto* arg = dyn_cast<CXXDefaultArgExpr>(s)) return walk(arg->getExpr());
  if (const auto* init = dyn_cast<CXXDefaultInitExpr>(s)) return walk(init->getExpr());

  if (const auto* c = dyn_cast<CallExpr>(s)) {
    on_call(*c);
  } else if (const auto* construct = dyn_cast<CXXConstructExpr>(s)) {
    on_construct(*construct);
  } else if (const auto* n = dyn_cast<CXXNewExpr>(s)) {
    const FunctionDecl* op = n->getOperatorNew();
    if (!op || !op->isReservedGlobalPlacementOperator()) hazard(Category::kHeap, "'new' expression", "new", n->getBeginLoc());
  } else if (const auto* d = dyn_cast<CXXDeleteExpr>(s)) {
    hazard(Category::kHeap, "'delete' expression", "delete", d->getBeginLoc());
    if (!d->getDestroyedType().isNull()) destroy(d->getDestroyedType(), d->getBeginLoc());
  } else if (isa<CXXThrowExpr>(s)) {
    hazard(Category::kException, "'throw' expression", "throw", s->getBeginLoc());
  } else if (isa<CXXTryStmt>(s)) {
    hazard(Category::kException, "'try' block", "try", s->getBeginLoc());
  } else if (const auto* cast = dyn_cast<CXXDynamicCastExpr>(s); cast && cast->getType()->isReferenceType()) {
    hazard(Category::kException, "'dynamic_cast' to a reference (throws std::bad_cast)", "dynamic_cast",
           cast->getBeginLoc());
  } else if (const auto* temporary = dyn_cast<CXXBindTemporaryExpr>(s)) {
    if (const CXXDestructorDecl* dtor = temporary->getTemporary()->getDestructor()) call(*dtor, temporary->getExprLoc());
  }
  for (const Stmt* child : s->children()) walk(child);
}

void GraphBuilder::on_var(const VarDecl& var) {
  if (!var.isConstexpr()) walk(var.getInit());
  if (var.hasLocalStorage()) destroy(var.getType(), var.getLocation());
}

void GraphBuilder::on_construct(const CXXConstructExpr& e) {
  const CXXConstructorDecl* ctor = e.getConstructor();
  if (is_dynamic_eigen(e.getType()) && !ctor->isDefaultConstructor() && !ctor->isMoveConstructor()) {
    hazard(Category::kHeap, "construction of dynamic-size '" + type_name(e.getType()) + "'", display_name(*ctor),
           e.getLocation());
    return;
  }
  call(*ctor, e.getLocation());
}

void GraphBuilder::on_call(const CallExpr& e) {
  const FunctionDecl* callee = e.getDirectCallee();
  const SourceLocation where = e.getExprLoc();
  if (!callee) {
    if (isa<CXXPseudoDestructorExpr>(e.getCallee()->IgnoreParens())) return;
    Location at = locate_(where);
    graph_.unverified.push_back({"indirect call: its target is not known statically", "indirect call at " + to_string(at), at});
    return;
  }
  if (unsigned id = callee->getBuiltinID()) {
    if (id == Builtin::BI__builtin_operator_new || id == Builtin::BI__builtin_operator_delete) {
      hazard(Category::kHeap, "call to '" + callee->getNameAsString() + "'", callee->getNameAsString(), where);
      return;
    }
    // Compiler builtins have no effect beyond their result; library
    // builtins (malloc, printf, sin) go through the rules.
    if (!context_.BuiltinInfo.isPredefinedLibFunction(id)) return;
  }
  if (const auto* method = dyn_cast<CXXMethodDecl>(callee); method && method->isVirtual()) {
    const Expr* object = nullptr;
    bool qualified = false;  // Base::f() is not dispatched
    if (const auto* member_call = dyn_cast<CXXMemberCallExpr>(&e)) {
      object = member_call->getImplicitObjectArgument();
      if (const auto* member = dyn_cast<MemberExpr>(member_call->getCallee()->IgnoreParens()))
        qualified = member->hasQualifier();
    } else if (const auto* op = dyn_cast<CXXOperatorCallExpr>(&e)) {
      object = op->getArg(0);
    }
    if (object && !qualified) {
      if (const CXXMethodDecl* target = method->getDevirtualizedMethod(object, false)) {
        callee = target;
      } else {
        std::string name = display_name(*method);
        hazard(Category::kVirtual, "call to virtual '" + name + "', dispatched at run time", name, where);
        if (method->isPure()) return;
      }
    }
  }
  call(*callee, where);
}

void GraphBuilder::call(const FunctionDecl& callee, SourceLocation where) {
  if (callee.isTrivial()) return;
  if (is_allocation_operator(callee)) {
    if (callee.isReservedGlobalPlacementOperator()) return;
    if (callee.isReplaceableGlobalAllocationFunction()) {
      std::string name = display_name(callee);
      hazard(Category::kHeap, "call to '" + name + "'", name, where);
      return;
    }
  }
  const Callee described = callee_of(callee);
  if (std::optional<Verdict> v = classify(described)) {
    if (v->kind == Verdict::kPure) return;
    std::string name = display_name(callee);
    hazard(v->category, "call to '" + name + "' (" + std::string(v->reason) + ")", name, where);
    return;
  }
  const FunctionDecl* definition = nullptr;
  if (callee.hasBody(definition)) {
    graph_.calls.push_back({current_, node(*definition), locate_(where)});
    return;
  }
  std::string name = display_name(callee);
  if (std::optional<Verdict> v = classify_without_body(described)) {
    hazard(v->category, "call to '" + name + "' (" + std::string(v->reason) + ")", name, where);
    return;
  }
  if (callee.isDefaulted()) return;
  const auto* proto = callee.getType()->getAs<FunctionProtoType>();
  const bool nothrow = proto && proto->isNothrow();
  graph_.unverified.push_back(
      {"'" + name + "' has no visible body" + (nothrow ? "" : " and is not noexcept"), name, locate_(where)});
}

}  // namespace bondc::rtcheck
