// A suppression must say why: without a reason it is an error and silences
// nothing; an unknown category is an error too.
#include <cstdlib>

void step() {
  void* p = std::malloc(16);  // rtcheck: allow(heap)
  std::free(p);               // rtcheck: allow(memory) reason: freed in the same step
}
