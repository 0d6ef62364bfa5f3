// A call into a library whose body rtcheck cannot see and which is not
// noexcept: listed as unverified, not an error. A noexcept one is listed too
// (its body may still allocate or block). math.h functions are known.
#include <cmath>

double vendor_filter(double x);                 // defined in a .so
double vendor_gain(int joint) noexcept;         // defined in a .so

double step(double x) { return vendor_filter(x) * vendor_gain(0) + std::atan2(x, 1.0); }
