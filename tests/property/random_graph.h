#pragma once
// Random bond graphs in the .bg language whose passivity is known by
// construction: passive pieces (storage with convex energies bounded below,
// resistors with e*f >= 0, sources that read no state) joined by power
// continuous interconnection (0/1 junctions, TF, GY, MTF), and, in half of
// them, one active piece planted and disguised (in a submodel, through an
// override, a parameter expression, a range, behind a transformer).

#include <cstdint>
#include <string>

namespace bondc::testing {

/// The active piece a graph holds (kNone: passive by construction).
enum class Planted {
  kNone,
  kNegativeResistor,           // e = b f with b < 0 somewhere in its range
  kNegativeConductance,        // f = e / b with b < 0
  kNonlinearNegativeResistor,  // e = b f - c f^3, c > 0
  kInputModulatedResistor,     // e = b u f, u an input of any sign
  kNegativeStiffness,          // H = k x^2 / 2 with k < 0 somewhere in its range
  kUnboundedStorage,           // H = k x^2 / 2 - k3 x^4 / 4, or H = F x
  kModulatedStorage,           // H = k (2 + sin(w t)) x^2 / 2, unguarded
  kStateModulatedSource,       // Se { e = -kf * c.x }
};

/// Where the coefficient or the element of the planted piece hides.
enum class Disguise {
  kInline,             // in the top model
  kParamExpression,    // its coefficient is `c1 - c2`, or its range bound is
  kSubmodel,           // inside a one-port submodel, with its own range
  kOverride,           // a submodel parameter without range, overridden by a number or a fixed outer parameter
  kOverrideRange,      // overridden by an outer parameter with a range (`b = b_top`, b_top in [-1, 2]);
                       // elaboration losing that range is a known bug of issue 22, fixed separately
  kNested,             // two submodels deep, overridden at each level
  kBehindTransformer,  // behind a TF or GY of its own
};

struct RandomGraph {
  std::string text;
  Planted planted = Planted::kNone;
  Disguise disguise = Disguise::kInline;
};

const char* planted_name(Planted p);
const char* disguise_name(Disguise d);

/// The graph of `seed`: the same text for the same seed.
RandomGraph random_graph(std::uint64_t seed);

}  // namespace bondc::testing
