#include "sumonav/nav/pci/pci_model.hpp"

#include <cmath>
#include <utility>

#include "sumonav/core/errors.hpp"

namespace sumonav::pci {

double evaluate_standardized(const Model& model, const double* const* newest) {
  const int taps = model.max_lag + 1;
  const int channels = model.input_count();
  double y = model.constant;
  for (const Cascade& c : model.cascades) {
    double u = 0.0;
    const int first = c.origin.channel < 0 ? 0 : c.origin.channel;
    const int last = c.origin.channel < 0 ? channels : c.origin.channel + 1;
    for (int p = first; p < last; ++p) {
      const double* g = c.impulse_response.col(p).data();
      const double* x = newest[p];
      for (int j = 0; j < taps; ++j) u += g[j] * x[-j];
    }
    // Horner: a0 + u (a1 + u (a2 + ...)).
    const Eigen::Index d_max = c.poly.size() - 1;
    double z = c.poly[d_max];
    for (Eigen::Index d = d_max - 1; d >= 0; --d) z = c.poly[d] + u * z;
    y += z;
  }
  return y;
}

Eigen::VectorXd predict(const Model& model, const Eigen::MatrixXd& x) {
  const int channels = model.input_count();
  if (x.cols() != channels) {
    throw DataError("pci predict", "model has " + std::to_string(channels) + " inputs, record has " +
                                       std::to_string(x.cols()) + " columns");
  }
  const Eigen::Index rows = x.rows();
  const Eigen::Index r = model.max_lag;
  if (rows < r + 1) {
    throw DataError("pci predict", "record has " + std::to_string(rows) + " rows; the model's maximum lag R = " +
                                       std::to_string(r) + " needs at least " + std::to_string(r + 1));
  }
  Eigen::MatrixXd xs(rows, channels);
  for (int p = 0; p < channels; ++p) {
    const ChannelScaling& s = model.inputs[static_cast<std::size_t>(p)];
    for (Eigen::Index n = 0; n < rows; ++n) {
      const double v = x(n, p);
      if (!std::isfinite(v)) {
        throw DataError("pci predict row " + std::to_string(n) + " input '" + s.name + "'", "value is not finite");
      }
      xs(n, p) = (v - s.offset) / s.scale;
    }
  }
  Eigen::VectorXd y_hat(rows - r);
  std::vector<const double*> newest(static_cast<std::size_t>(channels));
  for (Eigen::Index n = r; n < rows; ++n) {
    for (int p = 0; p < channels; ++p) newest[static_cast<std::size_t>(p)] = &xs(n, p);
    y_hat[n - r] = model.output_scale * evaluate_standardized(model, newest.data());
  }
  return y_hat;
}

StreamingPredictor::StreamingPredictor(Model model)
    : model_(std::move(model)),
      length_(model_.max_lag + 1),
      window_(Eigen::MatrixXd::Zero(2 * (model_.max_lag + 1), model_.input_count())),
      newest_(static_cast<std::size_t>(model_.input_count()), nullptr) {}

void StreamingPredictor::reset() noexcept {
  pos_ = 0;
  seen_ = 0;
  window_.setZero();
}

std::optional<double> StreamingPredictor::push(const Eigen::Ref<const Eigen::VectorXd>& x_n) {
  const int channels = model_.input_count();
  if (x_n.size() != channels) {
    throw DataError("pci streaming predict",
                    "expected " + std::to_string(channels) + " inputs, got " + std::to_string(x_n.size()));
  }
  // Each sample is written at pos and pos + length, so the newest R + 1 samples always sit
  // contiguously ending at pos + length.
  for (int p = 0; p < channels; ++p) {
    const ChannelScaling& s = model_.inputs[static_cast<std::size_t>(p)];
    const double v = x_n[p];
    if (!std::isfinite(v)) {
      throw DataError("pci streaming predict input '" + s.name + "'", "value is not finite");
    }
    const double xs = (v - s.offset) / s.scale;
    window_(pos_, p) = xs;
    window_(pos_ + length_, p) = xs;
    newest_[static_cast<std::size_t>(p)] = &window_(pos_ + length_, p);
  }
  pos_ = (pos_ + 1) % length_;
  if (seen_ < length_) ++seen_;
  if (seen_ < length_) return std::nullopt;
  return model_.output_scale * evaluate_standardized(model_, newest_.data());
}

}  // namespace sumonav::pci
