#pragma once
/// @file
/// A matrix of GiNaC expressions that stores only its nonzero entries.
///
/// The junction structure of a multibond of dimension n relates its n
/// components one by one: the Dirac structure, the pH matrices and the
/// Hessians of structured (diagonal, repeated) laws have O(n) nonzero
/// entries, not n^2. GiNaC::matrix stores all n^2 (a multibond of 4096
/// made the Dirac structure 12288 x 12288, 1.2 GB, and its inverse and
/// products O(n^3)); this type keeps the cost in the nonzeros.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace bondc::symbolic {

class SparseMatrix {
 public:
  using Row = std::map<unsigned, GiNaC::ex>;

  SparseMatrix() = default;
  SparseMatrix(unsigned rows, unsigned cols) : cols_(cols), rows_(rows) {}
  /// Implicit, so that small literal matrices can be passed where a sparse one is taken.
  SparseMatrix(const GiNaC::matrix& dense);  // NOLINT(google-explicit-constructor)
  static SparseMatrix identity(unsigned n);

  unsigned rows() const { return static_cast<unsigned>(rows_.size()); }
  unsigned cols() const { return cols_; }
  /// The entry, 0 when none is stored.
  GiNaC::ex operator()(unsigned r, unsigned c) const;
  /// Stores `v` (removes the entry when `v` is literally zero).
  void set(unsigned r, unsigned c, const GiNaC::ex& v);
  void add_to(unsigned r, unsigned c, const GiNaC::ex& v);
  const Row& row(unsigned r) const { return rows_[r]; }
  std::size_t nonzeros() const;
  /// No entry stored (entries are not brought to normal form first).
  bool is_zero() const { return nonzeros() == 0; }
  bool has(const GiNaC::ex& pattern) const;

  SparseMatrix transpose() const;
  SparseMatrix add(const SparseMatrix& other) const;
  SparseMatrix sub(const SparseMatrix& other) const;
  SparseMatrix mul(const SparseMatrix& other) const;
  SparseMatrix scaled(const GiNaC::ex& factor) const;
  /// Every entry expanded, the ones that expand to 0 dropped.
  SparseMatrix expanded() const;
  GiNaC::matrix dense() const;

 private:
  unsigned cols_ = 0;
  std::vector<Row> rows_;
};

/// The sets of indices that the nonzero entries of the square matrix `m`
/// connect (m(i, j) or m(j, i) nonzero): simultaneously permuted, `m` is
/// block diagonal with these blocks. Each block sorted, blocks ordered by
/// their first index.
std::vector<std::vector<unsigned>> coupled_blocks(const SparseMatrix& m);

/// The inverse of a square matrix, block by block (coupled_blocks): a block
/// larger than `max_block` is not inverted (nullopt, `why` says so), nor is
/// a singular one.
std::optional<SparseMatrix> inverse(const SparseMatrix& m, unsigned max_block, std::string& why);

/// d e / d v for the symbols v of `index` that occur in `e`, by the column
/// `index` gives them: a row of a Jacobian, computed from e's own symbols
/// instead of differentiating by every variable.
using SymbolColumns = std::map<GiNaC::ex, unsigned, GiNaC::ex_is_less>;
SparseMatrix::Row sparse_gradient(const GiNaC::ex& e, const SymbolColumns& index);
/// The same, or nullopt as soon as its expanded entries hold more than
/// `max_terms` terms together: a dense gradient (of (x_0 + ... + x_n)^2)
/// has n^2, which no later stage could handle either.
std::optional<SparseMatrix::Row> sparse_gradient(const GiNaC::ex& e, const SymbolColumns& index,
                                                 std::size_t max_terms);
/// Whether a symbol of `index` occurs in `e` (also where it differentiates to 0, as in sign(x)).
bool holds_any(const GiNaC::ex& e, const SymbolColumns& index);

}  // namespace bondc::symbolic
