#include "FoldoverFreeEnergy.h"

#include <deque>
#include <utility>
#include <vector>

namespace cm
{

int MinimizeLbfgs(const std::function<double(const Eigen::VectorXd&, Eigen::VectorXd&)>& energy,
  Eigen::VectorXd& x, const LbfgsOptions& options)
{
  Eigen::VectorXd gradient(x.size());
  double value = energy(x, gradient);
  std::deque<std::pair<Eigen::VectorXd, Eigen::VectorXd>> pairs; // (s, y), oldest first
  std::vector<double> alpha;
  // A steepest-descent step whose largest coordinate change is FirstStep.
  const auto steepest = [&options](const Eigen::VectorXd& g) {
    const double largest = g.cwiseAbs().maxCoeff();
    return Eigen::VectorXd(-g * (largest > 0.0 ? options.FirstStep / largest : 0.0));
  };
  int made = 0;
  for (; made < options.Iterations; ++made)
  {
    // Two-loop recursion: direction = −H ∇F, H the inverse Hessian of the pairs kept.
    Eigen::VectorXd direction;
    if (pairs.empty())
    {
      direction = steepest(gradient);
    }
    else
    {
      Eigen::VectorXd q = gradient;
      alpha.assign(pairs.size(), 0.0);
      for (int i = static_cast<int>(pairs.size()) - 1; i >= 0; --i)
      {
        alpha[i] = pairs[i].first.dot(q) / pairs[i].second.dot(pairs[i].first);
        q -= alpha[i] * pairs[i].second;
      }
      q *= pairs.back().first.dot(pairs.back().second) / pairs.back().second.squaredNorm();
      for (size_t i = 0; i < pairs.size(); ++i)
      {
        const double beta = pairs[i].second.dot(q) / pairs[i].second.dot(pairs[i].first);
        q += (alpha[i] - beta) * pairs[i].first;
      }
      direction = -q;
    }
    double slope = gradient.dot(direction);
    if (!(slope < 0.0))
    {
      pairs.clear();
      direction = steepest(gradient);
      slope = gradient.dot(direction);
      if (!(slope < 0.0))
      {
        break; // a stationary point
      }
    }
    Eigen::VectorXd trial, trialGradient(x.size());
    double trialValue = value;
    bool accepted = false;
    for (double step = 1.0; step > 1e-12 && !accepted; step *= 0.5)
    {
      trial = x + step * direction;
      trialValue = energy(trial, trialGradient);
      accepted = std::isfinite(trialValue) && trialValue <= value + 1e-4 * step * slope;
    }
    if (!accepted)
    {
      break;
    }
    Eigen::VectorXd s = trial - x, y = trialGradient - gradient;
    if (s.dot(y) > 1e-12 * s.norm() * y.norm())
    {
      pairs.emplace_back(std::move(s), std::move(y));
      if (static_cast<int>(pairs.size()) > options.Memory)
      {
        pairs.pop_front();
      }
    }
    const double decrease = value - trialValue;
    x = std::move(trial);
    gradient = std::move(trialGradient);
    value = trialValue;
    if (!(decrease > 1e-12 * std::abs(value)))
    {
      ++made;
      break;
    }
  }
  return made;
}

} // namespace cm
