// A controller that calls a plug-in through a virtual interface (a warning:
// the target is not known statically). A call the compiler can devirtualise
// (final class) is not reported.
struct Law {
  virtual ~Law() = default;
  virtual double torque(double q) const noexcept = 0;
};

struct Spring final : Law {
  double k = 10.0;
  double torque(double q) const noexcept override { return -k * q; }
};

double step(const Law& law, const Spring& spring, double q) { return law.torque(q) + spring.torque(q); }
