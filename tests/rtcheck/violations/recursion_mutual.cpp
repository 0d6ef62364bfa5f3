// Two functions that call each other.
namespace {
bool even(unsigned n);
bool odd(unsigned n) { return n == 0 ? false : even(n - 1); }
bool even(unsigned n) { return n == 0 ? true : odd(n - 1); }
}  // namespace

int step(unsigned tick) { return even(tick) ? 1 : -1; }
