#include "learning/mtrnn/mtrnn.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace ontogeny::learning::mtrnn {
namespace {

Eigen::VectorXd sigmoid(const Eigen::VectorXd& u) {
  return (1.0 + (-u.array()).exp()).inverse().matrix();
}

// The IO neurons start at the state whose activation is the first pattern.
Eigen::VectorXd logit(const Eigen::VectorXd& y) {
  const Eigen::ArrayXd c = y.array().min(1.0 - 1e-4).max(1e-4);
  return (c / (1.0 - c)).log().matrix();
}

void check_sequence(const Sequence& x, int io) {
  ONTOGENY_CHECK(x.size() >= 2, "MTRNN: a sequence needs at least 2 patterns, got {}", x.size());
  for (const auto& p : x) {
    ONTOGENY_CHECK(p.size() == io, "MTRNN: pattern of dimension {}, expected {}", p.size(), io);
  }
}

// Forward pass: states u(0..T-1), activations y(0..T-1), inputs z(0..T-2).
struct Trace {
  std::vector<Eigen::VectorXd> u, y, z;
};

}  // namespace

std::string MtrnnConfig::validate() const {
  if (io < 1) return "MTRNN: needs at least one input-output neuron";
  if (fast_context < 0 || slow_context < 0 || context() < 1) {
    return "MTRNN: needs at least one context neuron";
  }
  if (!(tau_io >= 1.0 && tau_fast >= 1.0 && tau_slow >= 1.0)) {
    return "MTRNN: time constants must be >= 1";
  }
  if (!(init_weight_range > 0.0)) return "MTRNN: init_weight_range must be > 0";
  return "";
}

Mtrnn::Mtrnn(const MtrnnConfig& config, std::mt19937_64& rng) : config_(config) {
  const std::string problem = config.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  const int n = config.neurons();
  const int io = config.io, fc = config.fast_context;
  Eigen::VectorXd tau(n);
  tau.head(io).setConstant(config.tau_io);
  tau.segment(io, fc).setConstant(config.tau_fast);
  tau.tail(config.slow_context).setConstant(config.tau_slow);
  gain_ = tau.cwiseInverse();
  leak_ = Eigen::VectorXd::Ones(n) - gain_;

  // Row = receiving neuron, column = sending neuron.
  mask_ = Eigen::MatrixXd::Ones(n, n);
  mask_.topLeftCorner(io, io).setZero();  // IO does not feed IO
  if (config.multiple_timescale) {
    mask_.block(0, io + fc, io, config.slow_context).setZero();  // SC -> IO
    mask_.block(io + fc, 0, config.slow_context, io).setZero();  // IO -> SC
  }
  std::uniform_real_distribution<double> u(-config.init_weight_range, config.init_weight_range);
  params_.weights.resize(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) params_.weights(r, c) = u(rng) * mask_(r, c);
  }
  params_.bias = Eigen::VectorXd::Zero(n);
}

namespace {

Trace forward(const Eigen::MatrixXd& w, const Eigen::VectorXd& b, const Eigen::VectorXd& leak,
              const Eigen::VectorXd& gain, int io, const Sequence& x,
              const Eigen::VectorXd& context, double beta) {
  const std::size_t steps = x.size();
  Trace t;
  t.u.reserve(steps);
  t.y.reserve(steps);
  t.z.reserve(steps);
  Eigen::VectorXd u0(w.rows());
  u0.head(io) = logit(x[0]);
  u0.tail(w.rows() - io) = context;
  t.u.push_back(u0);
  t.y.push_back(sigmoid(u0));
  for (std::size_t s = 0; s + 1 < steps; ++s) {
    Eigen::VectorXd z = t.y[s];
    z.head(io) = beta * x[s] + (1.0 - beta) * t.y[s].head(io);
    t.u.push_back(leak.cwiseProduct(t.u[s]) + gain.cwiseProduct(w * z + b));
    t.y.push_back(sigmoid(t.u.back()));
    t.z.push_back(std::move(z));
  }
  return t;
}

}  // namespace

std::vector<Eigen::VectorXd> Mtrnn::predict(const Sequence& x, const Eigen::VectorXd& context,
                                            double teacher_forcing) const {
  check_sequence(x, config_.io);
  const Trace t =
      forward(params_.weights, params_.bias, leak_, gain_, config_.io, x, context, teacher_forcing);
  std::vector<Eigen::VectorXd> out;
  for (std::size_t s = 1; s < t.y.size(); ++s) out.push_back(t.y[s].head(config_.io));
  return out;
}

std::vector<Eigen::VectorXd> Mtrnn::continue_after(const Sequence& history,
                                                   const Eigen::VectorXd& context,
                                                   int steps) const {
  ONTOGENY_CHECK(!history.empty(), "MTRNN: continue_after needs a history");
  for (const auto& p : history) {
    ONTOGENY_CHECK(p.size() == config_.io, "MTRNN: pattern of wrong dimension {}, expected {}",
                   p.size(), config_.io);
  }
  const int io = config_.io;
  const int n = config_.neurons();
  Eigen::VectorXd u(n);
  u.head(io) = logit(history[0]);
  u.tail(n - io) = context;
  Eigen::VectorXd y = sigmoid(u);
  std::vector<Eigen::VectorXd> out;
  const std::size_t total = history.size() + static_cast<std::size_t>(std::max(steps, 0));
  for (std::size_t s = 0; s + 1 < total; ++s) {
    Eigen::VectorXd z = y;
    if (s < history.size()) z.head(io) = history[s];  // observed: open loop; later: own output
    u = leak_.cwiseProduct(u) + gain_.cwiseProduct(params_.weights * z + params_.bias);
    y = sigmoid(u);
    if (s + 1 >= history.size()) out.push_back(y.head(io));
  }
  return out;
}

std::vector<Eigen::VectorXd> Mtrnn::generate(const Eigen::VectorXd& x0,
                                             const Eigen::VectorXd& context, int steps) const {
  // Closed loop needs no observations beyond x0: pad with x0, which teacher forcing 0 ignores.
  Sequence x(static_cast<std::size_t>(steps) + 1, x0);
  return predict(x, context, 0.0);
}

double Mtrnn::loss_and_gradient(const Sequence& x, const Eigen::VectorXd& context,
                                double teacher_forcing, Parameters* grad,
                                Eigen::VectorXd* grad_context) const {
  check_sequence(x, config_.io);
  const int io = config_.io;
  const double beta = teacher_forcing;
  const Trace t = forward(params_.weights, params_.bias, leak_, gain_, io, x, context, beta);
  const std::size_t steps = x.size();
  double loss = 0.0;
  for (std::size_t s = 1; s < steps; ++s) loss += 0.5 * (t.y[s].head(io) - x[s]).squaredNorm();
  if (!grad && !grad_context) return loss;

  // Backpropagation through time; du_next is dL/du(s+1).
  const int n = config_.neurons();
  Eigen::VectorXd du_next = Eigen::VectorXd::Zero(n);
  for (std::size_t s = steps; s-- > 0;) {
    Eigen::VectorXd dy = Eigen::VectorXd::Zero(n);
    if (s >= 1) dy.head(io) = t.y[s].head(io) - x[s];
    Eigen::VectorXd du = Eigen::VectorXd::Zero(n);
    if (s + 1 < steps) {
      const Eigen::VectorXd pre = gain_.cwiseProduct(du_next);  // dL/d(W z(s) + b)
      if (grad) {
        grad->weights += (pre * t.z[s].transpose()).cwiseProduct(mask_);
        grad->bias += pre;
      }
      Eigen::VectorXd dz = params_.weights.transpose() * pre;
      dz.head(io) *= (1.0 - beta);  // the IO input is the network's own output only in part
      dy += dz;
      du = leak_.cwiseProduct(du_next);
    }
    const Eigen::ArrayXd y = t.y[s].array();
    du += (dy.array() * y * (1.0 - y)).matrix();
    du_next = du;
  }
  if (grad_context) *grad_context += du_next.tail(n - io);
  return loss;
}

double mean_squared_error(const Mtrnn& net, const Sequence& x, const Eigen::VectorXd& context,
                          double teacher_forcing) {
  const auto p = net.predict(x, context, teacher_forcing);
  double sum = 0.0;
  for (std::size_t s = 0; s < p.size(); ++s) sum += (p[s] - x[s + 1]).squaredNorm();
  return sum / (static_cast<double>(p.size()) * net.config().io);
}

namespace {

// Adam state for one block of parameters.
struct Adam {
  Eigen::MatrixXd m, v;
  void step(Eigen::MatrixXd& param, const Eigen::MatrixXd& g, const TrainingOptions& o, int t) {
    if (m.size() == 0) {
      m = Eigen::MatrixXd::Zero(g.rows(), g.cols());
      v = m;
    }
    m = o.beta1 * m + (1.0 - o.beta1) * g;
    v = o.beta2 * v + (1.0 - o.beta2) * g.cwiseProduct(g);
    const double c1 = 1.0 - std::pow(o.beta1, t), c2 = 1.0 - std::pow(o.beta2, t);
    param -= (o.learning_rate * (m / c1).array() / ((v / c2).array().sqrt() + o.epsilon)).matrix();
  }
};

}  // namespace

TrainingResult train(Mtrnn& net, const std::vector<Sequence>& sequences,
                     const TrainingOptions& options) {
  ONTOGENY_CHECK(!sequences.empty(), "MTRNN train: no sequences");
  const MtrnnConfig& cfg = net.config();
  TrainingResult result;
  result.initial_contexts.assign(sequences.size(), Eigen::VectorXd::Zero(cfg.context()));
  double per_step = 0.0;
  for (const Sequence& s : sequences) per_step += static_cast<double>(s.size() - 1) * cfg.io;
  Adam adam_w, adam_b;
  std::vector<Adam> adam_c(sequences.size());
  for (int epoch = 1; epoch <= options.epochs; ++epoch) {
    if (options.stop_requested && options.stop_requested()) {
      result.stopped = true;
      break;
    }
    Parameters g{Eigen::MatrixXd::Zero(cfg.neurons(), cfg.neurons()),
                 Eigen::VectorXd::Zero(cfg.neurons())};
    double loss = 0.0;
    std::vector<Eigen::VectorXd> gc(sequences.size(), Eigen::VectorXd::Zero(cfg.context()));
    for (std::size_t i = 0; i < sequences.size(); ++i) {
      loss += net.loss_and_gradient(sequences[i], result.initial_contexts[i],
                                    options.teacher_forcing, &g, &gc[i]);
    }
    const double mse = 2.0 * loss / per_step;
    result.loss_per_epoch.push_back(mse);
    result.epochs = epoch;
    if (mse < options.target_loss) break;
    Parameters& p = net.mutable_parameters();
    adam_w.step(p.weights, g.weights, options, epoch);
    p.weights = p.weights.cwiseProduct(net.connectivity());  // forbidden weights stay zero
    Eigen::MatrixXd bias = p.bias;
    adam_b.step(bias, g.bias, options, epoch);
    p.bias = bias;
    for (std::size_t i = 0; i < sequences.size(); ++i) {
      Eigen::MatrixXd c = result.initial_contexts[i];
      adam_c[i].step(c, gc[i], options, epoch);
      result.initial_contexts[i] = c;
    }
  }
  return result;
}

}  // namespace ontogeny::learning::mtrnn
