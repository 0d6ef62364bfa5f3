#pragma once
/// @file
/// Counts heap allocations in a test binary that links
/// bondc::allocation_counter, which replaces the global operator new. The
/// zero-allocation tests of every generated hot path read it around the
/// calls they check.

namespace bondc::testing {

/// Number of calls to any operator new since the program started.
long allocation_count() noexcept;

}  // namespace bondc::testing
