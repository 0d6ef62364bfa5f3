// Forward kinematics of a chain written recursively.
struct Chain {
  double lengths[3] = {0.4, 0.3, 0.1};
  double reach(int i) const { return i < 0 ? 0.0 : lengths[i] + reach(i - 1); }
  double step() const { return reach(2); }
};
