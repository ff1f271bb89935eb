#include "brain/network.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "core/quoted_list.h"

namespace evo {

double bipolar_sigmoid(double x) { return 2.0 / (1.0 + std::exp(-x)) - 1.0; }

const char* layout_name(BrainLayout l) {
  switch (l) {
    case BrainLayout::Bend: return "bend";
    case BrainLayout::Preview: return "preview";
    case BrainLayout::Rudder: return "rudder";
    case BrainLayout::Paper: break;
  }
  return "paper";
}

bool layout_from_name(const std::string& name, BrainLayout* out) {
  for (BrainLayout l : kBrainLayouts)
    if (name == layout_name(l) || (name.empty() && l == BrainLayout::Paper)) {
      *out = l;
      return true;
    }
  return false;
}

std::string layout_choices() { return quoted_list(kBrainLayouts, layout_name); }

size_t NetworkShape::weight_count() const {
  return size_t(hidden) * size_t(inputs()) + size_t(outputs()) * size_t(hidden + 1);
}

size_t NetworkShape::paper_weight_count() const { return size_t(hidden + 1) * size_t(4 * dof + 9); }

Network::Network(NetworkShape shape, std::vector<double> weights) : shape_(shape), weights_(std::move(weights)) {
  if (shape_.dof < 1 || shape_.hidden < 1 || weights_.size() != shape_.weight_count())
    throw std::invalid_argument("Network: weights do not match the shape");
}

void Network::evaluate(const double* in, double* out) const {
  const int n_in = shape_.inputs(), n_hidden = shape_.hidden, n_out = shape_.outputs();
  std::vector<double> h(static_cast<size_t>(n_hidden));
  const double* w = weights_.data();
  for (int j = 0; j < n_hidden; ++j, w += n_in) {
    double sum = 0.0;
    for (int i = 0; i < n_in; ++i) sum += w[i] * in[i];
    h[size_t(j)] = bipolar_sigmoid(sum);
  }
  for (int k = 0; k < n_out; ++k, w += n_hidden + 1) {
    double sum = w[n_hidden];  // bias
    for (int j = 0; j < n_hidden; ++j) sum += w[j] * h[size_t(j)];
    out[k] = bipolar_sigmoid(sum);
  }
}

void network_inputs(const double velocity_bl[3], const double target_bl[3], const double* preview_bl,
                    const std::vector<double>& previous_outputs, std::vector<double>& x) {
  x.clear();
  x.insert(x.end(), velocity_bl, velocity_bl + 3);
  x.insert(x.end(), target_bl, target_bl + 3);
  if (preview_bl) x.insert(x.end(), preview_bl, preview_bl + 3);
  x.insert(x.end(), previous_outputs.begin(), previous_outputs.end());
  x.push_back(1.0);
}

CycleCommand decode_outputs(const std::vector<double>& o, int dof, double base_period) {
  CycleCommand c;
  c.scale.resize(size_t(dof));
  c.warp.resize(size_t(dof));
  for (int k = 0; k < dof; ++k) {
    c.scale[size_t(k)] = 1.0 + o[size_t(k)];
    c.warp[size_t(k)] = kMaxWarp * o[size_t(dof + k)];
  }
  c.period = std::clamp(base_period * std::pow(kPeriodRange, o[size_t(2 * dof)]), kMinCyclePeriod, kMaxCyclePeriod);
  if (o.size() >= size_t(3 * dof + 1)) c.bend.assign(o.begin() + 2 * dof + 1, o.begin() + 3 * dof + 1);
  return c;
}

CycleCommand neutral_command(int dof, double base_period) {
  return decode_outputs(std::vector<double>(size_t(2 * dof + 1), 0.0), dof, base_period);
}

std::string validate_brain(const BrainRecord& r, int dof) {
  if (r.name.empty()) return "name: empty";
  if (r.hidden < 1 || r.hidden > kMaxHiddenUnits)
    return "hidden: " + std::to_string(r.hidden) + " is outside [1, " + std::to_string(kMaxHiddenUnits) + "]";
  BrainLayout layout;
  if (!layout_from_name(r.layout, &layout)) return "layout: \"" + r.layout + "\" is not " + layout_choices();
  const NetworkShape shape{dof, r.hidden, layout};
  if (r.weights.size() != shape.weight_count())
    return "weights: " + std::to_string(r.weights.size()) + " values, " + std::to_string(dof) + " motors and " +
           std::to_string(r.hidden) + " hidden units need " + std::to_string(shape.weight_count()) +
           (layout != BrainLayout::Paper ? std::string(" (layout ") + layout_name(layout) + ")" : "");
  for (size_t i = 0; i < r.weights.size(); ++i)
    if (!std::isfinite(r.weights[i]) || std::abs(r.weights[i]) > kMaxBrainWeight)
      return "weights[" + std::to_string(i) + "]: not a finite number within ±" + std::to_string(int(kMaxBrainWeight));
  return "";
}

Network network_from_record(const BrainRecord& r, int dof, const std::string& source, int index) {
  const std::string problem = validate_brain(r, dof);
  // problem is "FIELD: what", so the message reads "SOURCE: brains[i].FIELD: what".
  if (!problem.empty()) throw InputError(input_message(source, "", "brains[" + std::to_string(index) + "]." + problem));
  BrainLayout layout = BrainLayout::Paper;
  layout_from_name(r.layout, &layout);
  return Network({dof, r.hidden, layout}, r.weights);
}

}  // namespace evo
