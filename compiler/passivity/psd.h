#pragma once
/// @file
/// Positive (semi-)definiteness of symbolic matrices over a domain: the
/// check behind linear resistor laws, quadratic energies and the matrix
/// [R P; P^T S] of the port-Hamiltonian form.
///
/// A symmetric matrix is positive semi-definite if and only if all its
/// principal minors are non-negative (not only the leading ones: [[0, 0],
/// [0, -1]] has leading minors 0 and 0). The matrix is symmetrised, split
/// into the blocks that its nonzero off-diagonal entries connect (it is PSD
/// if and only if each block is), and every principal minor of each block
/// is computed by GiNaC, brought to normal form (which cancels k1 k2 + k2^2
/// - k2^2 exactly) and shown non-negative by passivity/bounds.h.

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "passivity/bounds.h"
#include "symbolic/sparse_matrix.h"

namespace bondc::passivity {

/// Blocks larger than this are not expanded into their 2^n - 1 minors.
inline constexpr unsigned kMaxPsdBlock = 8;

struct PsdProof {
  bool proved = false;
  /// The minors that were not shown non-negative (in normal form), for a
  /// search for a counterexample.
  std::vector<GiNaC::ex> open_minors;
  /// Why the proof was not attempted for a block, when it was not.
  std::string limit;
};

PsdProof prove_psd(const symbolic::SparseMatrix& m, const Domain& domain);
/// Positive definite: every leading principal minor of every block shown
/// positive (Sylvester's criterion).
bool proves_positive_definite(const symbolic::SparseMatrix& m, const Domain& domain);

}  // namespace bondc::passivity
