// A status message kept in a std::string and rebuilt in the control loop.
#include <string>

struct Status {
  std::string text;
};

void outputs(Status& s) { s.text = "joint-space impedance controller: tracking"; }
