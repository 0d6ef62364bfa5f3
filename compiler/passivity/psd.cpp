#include "passivity/psd.h"

#include <algorithm>
#include <set>

namespace bondc::passivity {
namespace {

using symbolic::SparseMatrix;

// The rows and columns of `m` (symmetric) in `rows`, a principal submatrix.
GiNaC::matrix principal(const SparseMatrix& m, const std::vector<unsigned>& rows) {
  auto n = static_cast<unsigned>(rows.size());
  GiNaC::matrix sub(n, n);
  for (unsigned r = 0; r < n; ++r)
    for (unsigned c = 0; c < n; ++c) sub(r, c) = m(rows[r], rows[c]);
  return sub;
}

GiNaC::ex minor(const GiNaC::matrix& block, const std::vector<unsigned>& rows) {
  auto n = static_cast<unsigned>(rows.size());
  GiNaC::matrix sub(n, n);
  for (unsigned r = 0; r < n; ++r)
    for (unsigned c = 0; c < n; ++c) sub(r, c) = block(rows[r], rows[c]);
  return sub.determinant().normal();
}

// (m + m^T) / 2 with its entries in normal form.
SparseMatrix symmetric_part(const SparseMatrix& m) {
  SparseMatrix sum = m.add(m.transpose());
  SparseMatrix s(m.rows(), m.cols());
  for (unsigned r = 0; r < sum.rows(); ++r)
    for (const auto& [c, v] : sum.row(r)) s.set(r, c, (v / 2).normal());
  return s;
}

// Blocks by their entries, so that a repeated one is decided once.
struct EntriesLess {
  bool operator()(const GiNaC::matrix& a, const GiNaC::matrix& b) const {
    if (a.rows() != b.rows()) return a.rows() < b.rows();
    GiNaC::ex_is_less less;
    for (unsigned r = 0; r < a.rows(); ++r)
      for (unsigned c = 0; c < a.cols(); ++c) {
        if (less(a(r, c), b(r, c))) return true;
        if (less(b(r, c), a(r, c))) return false;
      }
    return false;
  }
};

}  // namespace

PsdProof prove_psd(const SparseMatrix& m, const Domain& domain) {
  SparseMatrix s = symmetric_part(m);
  PsdProof proof;
  proof.proved = true;
  std::set<GiNaC::matrix, EntriesLess> decided;
  for (const std::vector<unsigned>& block : symbolic::coupled_blocks(s)) {
    auto n = static_cast<unsigned>(block.size());
    if (n > kMaxPsdBlock) {
      proof.proved = false;
      proof.limit = "a coupled block of " + std::to_string(n) + " rows exceeds the " +
                    std::to_string(kMaxPsdBlock) + " whose principal minors the prover expands";
      continue;
    }
    GiNaC::matrix entries = principal(s, block);
    if (!decided.insert(entries).second) continue;  // the same entries: the same minors, decided (and reported) once
    for (unsigned subset = 1; subset < (1u << n); ++subset) {
      std::vector<unsigned> rows;
      for (unsigned k = 0; k < n; ++k)
        if (subset & (1u << k)) rows.push_back(k);
      GiNaC::ex d = minor(entries, rows);
      if (proves_nonnegative(d, domain)) continue;
      proof.proved = false;
      proof.open_minors.push_back(d);
    }
  }
  return proof;
}

bool proves_positive_definite(const SparseMatrix& m, const Domain& domain) {
  SparseMatrix s = symmetric_part(m);
  std::set<GiNaC::matrix, EntriesLess> decided;
  for (const std::vector<unsigned>& block : symbolic::coupled_blocks(s)) {
    if (block.size() > kMaxPsdBlock) return false;
    GiNaC::matrix entries = principal(s, block);
    if (!decided.insert(entries).second) continue;
    std::vector<unsigned> rows;
    for (unsigned k = 0; k < entries.rows(); ++k) {
      rows.push_back(k);
      if (!proves_positive(minor(entries, rows), domain)) return false;
    }
  }
  return true;
}

}  // namespace bondc::passivity
