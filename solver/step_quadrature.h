// Integrals of rates over the steps of an integrator, outside its Newton iteration: energy and loss meters
// (E' = P) need no unknown in the DAE, yet keep an error control of their own.
//
// Each step [a, b] of IDAS is integrated on IDAS's interpolating polynomial (the rates at any t in the last step
// come from IDAGetDky's y(t), y'(t)) by adaptive Simpson: a piece is accepted when Simpson's rule on the whole
// piece and on its two halves agree to 15 times the piece's share of the tolerance (Richardson: the halves'
// error is about their difference / 15), and the halves are then combined into Boole's rule (order 6);
// otherwise both halves are refined, at most `max_depth` times. The tolerance of meter i on a step is
// rtol |Q_i| + atol_i, with Q_i the meter's value at the step's end: the weights IDAS uses for its states.
// The rates at the step's ends are passed in, so consecutive steps share them (3 new evaluations per step
// when the first test passes).
//
// Reference: adaptive Simpson quadrature with Richardson extrapolation, e.g. Gander & Gautschi, "Adaptive
// quadrature - revisited", BIT 40 (2000) 84-101.
#pragma once

#include <functional>
#include <vector>

namespace edrive {

class StepQuadrature {
 public:
  // rates(t, out): the n rates at time t (within the step being integrated).
  using Rates = std::function<void(double t, double* out)>;

  StepQuadrature(std::size_t n, double rtol, std::vector<double> atol, int max_depth = 12);

  // Adds the integrals over [a, b] to `sums` (size n). f_a, f_b: the rates at a and b.
  void integrate(double a, double b, const double* f_a, const double* f_b, const Rates& rates, double* sums);

  std::size_t size() const { return n_; }
  long evaluations() const { return evaluations_; }  // calls of `rates`
  long refinements() const { return refinements_; }  // pieces halved
  // Pieces accepted at max_depth without meeting the tolerance (a rate with a kink inside a step).
  long unconverged() const { return unconverged_; }

 private:
  struct Piece {
    double a, b;
    std::vector<double> fa, fm, fb, whole;  // rates at a, (a+b)/2, b; Simpson on [a, b]
    int depth;
  };
  void refine(const Piece& p, double step_length, const double* sums_at_end, const Rates& rates, double* add);
  void simpson(double a, double b, const std::vector<double>& fa, const std::vector<double>& fm,
               const std::vector<double>& fb, std::vector<double>& out) const;

  std::size_t n_;
  double rtol_;
  std::vector<double> atol_;
  int max_depth_;
  long evaluations_ = 0, refinements_ = 0, unconverged_ = 0;
};

}  // namespace edrive
