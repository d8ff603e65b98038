#pragma once
// Multiple timescale recurrent neural network (MTRNN) with sigmoid neurons only, as paper 002
// uses for its self-motion predictor (SMP) and task-relevant feature predictor (TRFP); after
// Yamashita & Tani (2008), whose input-output layer was softmax, here sigmoid throughout
// (paper 002 Sec. II-C and its ref. [29]).
//
// Neurons are leaky integrators. With u the internal state, y = sigmoid(u) the activation, and
// z(t) the network's input vector at step t (its input-output part is the observed pattern x(t),
// or the network's own prediction, see `teacher_forcing`; its context part is the context
// activations):
//     u(t+1) = (1 - 1/tau) .* u(t) + (1/tau) .* (W z(t) + b)
//     prediction of x(t+1) = y_IO(t+1)
// Groups: input-output (IO), fast context (FC), slow context (SC), each with its own tau.
// Connectivity: IO does not feed IO; in multiple-timescale mode SC and IO are disconnected
// (IO <-> FC <-> SC); in single-timescale mode all context neurons connect with IO both ways.
// A sequence is recalled from its own learned initial context state u_C(0) (paper 002: the
// "context" that identifies a sequence). Training is backpropagation through time on
//     L = 1/2 sum_{t=1..T-1} |y_IO(t) - x(t)|^2
// with Adam over the weights, biases and every sequence's initial context state.
//
// Plain Eigen, no tensor or autodiff library: the networks have at most a few dozen neurons and
// sequences of tens of steps, so hand-written BPTT on dense Eigen matrices is both the fastest
// option and one the finite-difference test checks exactly.

#include <Eigen/Core>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace ontogeny::learning::mtrnn {

struct MtrnnConfig {
  int io = 4;  // input-output neurons: the pattern's dimension (patterns lie in (0, 1))
  int fast_context = 5;
  int slow_context = 5;
  double tau_io = 7.0;  // paper 002 Table I
  double tau_fast = 20.0;
  double tau_slow = 20.0;
  bool multiple_timescale = false;  // paper 002 uses single-timescale mode for SMP and TRFP
  double init_weight_range = 0.1;   // weights start uniform in [-r, r]

  int neurons() const { return io + fast_context + slow_context; }
  int context() const { return fast_context + slow_context; }
  // "" if valid, else what is wrong.
  std::string validate() const;
};

// One training sequence: patterns x(0..T-1), each of dimension `io`, values in (0, 1).
using Sequence = std::vector<Eigen::VectorXd>;

struct Parameters {
  Eigen::MatrixXd weights;  // neurons x neurons, zero where not connected
  Eigen::VectorXd bias;     // neurons
};

class Mtrnn {
 public:
  Mtrnn(const MtrnnConfig& config, std::mt19937_64& rng);

  const MtrnnConfig& config() const { return config_; }
  const Parameters& parameters() const { return params_; }
  Parameters& mutable_parameters() { return params_; }
  // 1 where a weight exists, 0 where the architecture forbids it.
  const Eigen::MatrixXd& connectivity() const { return mask_; }

  // Predictions y_IO(1..T-1) for a sequence given its initial context state. `teacher_forcing`
  // in [0, 1] mixes the IO input: 1 feeds the observed x(t) (open loop), 0 feeds the network's
  // own previous prediction (closed loop), values between blend them.
  std::vector<Eigen::VectorXd> predict(const Sequence& x, const Eigen::VectorXd& initial_context,
                                       double teacher_forcing) const;
  // Feeds the observed `history` (open loop), then continues closed loop: the `steps` patterns
  // predicted after the last observation.
  std::vector<Eigen::VectorXd> continue_after(const Sequence& history,
                                              const Eigen::VectorXd& initial_context,
                                              int steps) const;
  // Closed-loop generation of `steps` patterns after x0.
  std::vector<Eigen::VectorXd> generate(const Eigen::VectorXd& x0,
                                        const Eigen::VectorXd& initial_context, int steps) const;

  // Loss L (above) of one sequence, and its gradients; `grad` and `grad_context` are added to.
  double loss_and_gradient(const Sequence& x, const Eigen::VectorXd& initial_context,
                           double teacher_forcing, Parameters* grad,
                           Eigen::VectorXd* grad_context) const;

 private:
  Eigen::VectorXd leak_;  // 1 - 1/tau per neuron
  Eigen::VectorXd gain_;  // 1/tau per neuron
  MtrnnConfig config_;
  Parameters params_;
  Eigen::MatrixXd mask_;
};

struct TrainingOptions {
  int epochs = 2000;
  double learning_rate = 0.01;  // Adam
  double beta1 = 0.9, beta2 = 0.999, epsilon = 1e-8;
  double teacher_forcing = 1.0;
  double target_loss = 0.0;  // stop early when the mean loss per step falls below this
  // Asked before every epoch (tens of microseconds apart); true ends training where it is, with
  // TrainingResult::stopped set. Unset: train every epoch. A run's stop request goes here.
  std::function<bool()> stop_requested = nullptr;
};

struct TrainingResult {
  std::vector<double> loss_per_epoch;             // mean squared error per step and dimension
  std::vector<Eigen::VectorXd> initial_contexts;  // one per sequence, for recall
  int epochs = 0;
  bool stopped = false;  // TrainingOptions::stop_requested ended it before `epochs`
};

// Learns the weights and one initial context state per sequence. Deterministic given the
// network's initial weights and the sequences.
TrainingResult train(Mtrnn& net, const std::vector<Sequence>& sequences,
                     const TrainingOptions& options);

// Mean squared error per step and dimension of the predictions of `x`.
double mean_squared_error(const Mtrnn& net, const Sequence& x, const Eigen::VectorXd& context,
                          double teacher_forcing);

}  // namespace ontogeny::learning::mtrnn
