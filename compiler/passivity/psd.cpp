#include "passivity/psd.h"

#include <algorithm>

namespace bondc::passivity {
namespace {

// The rows and columns of `m` (symmetric) in `rows`, a principal submatrix.
GiNaC::matrix principal(const GiNaC::matrix& m, const std::vector<unsigned>& rows) {
  auto n = static_cast<unsigned>(rows.size());
  GiNaC::matrix sub(n, n);
  for (unsigned r = 0; r < n; ++r)
    for (unsigned c = 0; c < n; ++c) sub(r, c) = m(rows[r], rows[c]);
  return sub;
}

GiNaC::ex minor(const GiNaC::matrix& m, const std::vector<unsigned>& rows) {
  return principal(m, rows).determinant().normal();
}

// The blocks of indices connected by nonzero off-diagonal entries.
std::vector<std::vector<unsigned>> blocks(const GiNaC::matrix& s) {
  unsigned n = s.rows();
  std::vector<int> block(n, -1);
  std::vector<std::vector<unsigned>> out;
  for (unsigned start = 0; start < n; ++start) {
    if (block[start] >= 0) continue;
    block[start] = static_cast<int>(out.size());
    std::vector<unsigned> members{start};
    for (std::size_t k = 0; k < members.size(); ++k)
      for (unsigned j = 0; j < n; ++j)
        if (block[j] < 0 && !s(members[k], j).is_zero()) {
          block[j] = block[start];
          members.push_back(j);
        }
    std::sort(members.begin(), members.end());
    out.push_back(std::move(members));
  }
  return out;
}

// (m + m^T) / 2 with its entries in normal form.
GiNaC::matrix symmetric_part(const GiNaC::matrix& m) {
  GiNaC::matrix s(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned c = 0; c < m.cols(); ++c) s(r, c) = ((m(r, c) + m(c, r)) / 2).normal();
  return s;
}

}  // namespace

PsdProof prove_psd(const GiNaC::matrix& m, const Domain& domain) {
  GiNaC::matrix s = symmetric_part(m);
  PsdProof proof;
  proof.proved = true;
  for (const std::vector<unsigned>& block : blocks(s)) {
    auto n = static_cast<unsigned>(block.size());
    if (n > kMaxPsdBlock) {
      proof.proved = false;
      proof.limit = "a coupled block of " + std::to_string(n) + " rows exceeds the " +
                    std::to_string(kMaxPsdBlock) + " whose principal minors the prover expands";
      continue;
    }
    for (unsigned subset = 1; subset < (1u << n); ++subset) {
      std::vector<unsigned> rows;
      for (unsigned k = 0; k < n; ++k)
        if (subset & (1u << k)) rows.push_back(block[k]);
      GiNaC::ex d = minor(s, rows);
      if (proves_nonnegative(d, domain)) continue;
      proof.proved = false;
      proof.open_minors.push_back(d);
    }
  }
  return proof;
}

bool proves_positive_definite(const GiNaC::matrix& m, const Domain& domain) {
  GiNaC::matrix s = symmetric_part(m);
  std::vector<unsigned> rows;
  for (unsigned k = 0; k < s.rows(); ++k) {
    rows.push_back(k);
    if (!proves_positive(minor(s, rows), domain)) return false;
  }
  return true;
}

}  // namespace bondc::passivity
