// A sample buffer created and destroyed in every control step.
struct Filter {
  double step(double x) {
    double* window = new double[8];
    window[0] = x;
    double y = window[0];
    delete[] window;
    return y;
  }
};

double run(Filter& f) { return f.step(1.0); }
