#pragma once
// An identified parallel-cascade model and its evaluation, batch and streaming.
//
// The model works on standardised signals: each input channel p enters as
// x'_p(n) = (x_p(n) - offset_p) / scale_p, and the output is y(n) = output_scale * y'(n) with
//   y'(n) = constant + sum_k sum_d a_kd u_k(n)^d,
//   u_k(n) = sum_p sum_{j=0..R} g_k(j, p) x'_p(n - j).
// Each impulse response g_k is normalised so that u_k has unit mean square on the training
// record (seed section 4, "g~ = g / sqrt(M)").

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace sumonav::pci {

/// How a candidate's impulse response was built (seed eqs. 4-6), kept for the report.
struct CandidateOrigin {
  int order = 1;        ///< cross-correlation order 1, 2 or 3
  int channel = -1;     ///< input channel filtered; -1: all channels (LinearElement::all_inputs)
  int lag_a1 = -1;      ///< A or A1 (order >= 2), else -1
  int lag_a2 = -1;      ///< A2 (order 3), else -1
  int channel_a1 = -1;  ///< channel of the A1 slice (order >= 2)
  int channel_a2 = -1;  ///< channel of the A2 slice (order 3)
  int sign_a1 = 0;      ///< +1 / -1 sign of the c delta term at A1
  int sign_a2 = 0;      ///< +1 / -1 sign of the c delta term at A2
};

/// One LN cascade: a dynamic linear element followed by a static polynomial.
struct Cascade {
  CandidateOrigin origin;
  /// g_k(j, p): (R + 1) rows (lag j), one column per input channel; channels the cascade does
  /// not filter are zero.
  Eigen::MatrixXd impulse_response;
  /// sqrt(M): root mean square of the unnormalised linear output on the training record.
  double normalization = 1.0;
  /// a_k0 .. a_kD, monomial coefficients in the unit-mean-square linear output u_k.
  Eigen::VectorXd poly;
};

/// Per-channel standardisation.
struct ChannelScaling {
  std::string name;
  double offset = 0.0;
  double scale = 1.0;
};

/// A fitted parallel-cascade model.
struct Model {
  int max_lag = 0;                     ///< R [samples]
  int degree = 0;                      ///< D
  std::vector<ChannelScaling> inputs;  ///< one per input channel, in record order
  std::string output_name;
  double output_scale = 1.0;
  double constant = 0.0;  ///< standardised-output constant: the output mean,
                          ///< or its joint least-squares value (Refit::joint)
  std::vector<Cascade> cascades;

  int input_count() const noexcept { return static_cast<int>(inputs.size()); }
};

/// Model output for every sample that has a full history: rows R .. N-1 of x (N rows, one
/// column per model input), so the result has N - R entries, entry i belonging to row R + i.
/// Throws DataError if x has the wrong number of columns, fewer than R + 1 rows, or a
/// non-finite value.
Eigen::VectorXd predict(const Model& model, const Eigen::MatrixXd& x);

/// One-sample-at-a-time evaluation for use inside filters: O((R + 1) * K * channels) per
/// sample, no allocation after construction. Gives exactly the numbers of predict().
class StreamingPredictor {
 public:
  explicit StreamingPredictor(Model model);

  /// Feeds the inputs of the next sample (one value per model input, in model order). Returns
  /// the model output once R + 1 samples have been seen, std::nullopt before.
  std::optional<double> push(const Eigen::Ref<const Eigen::VectorXd>& x_n);
  /// Forgets the history (e.g. after a gap in the input).
  void reset() noexcept;
  const Model& model() const noexcept { return model_; }

 private:
  Model model_;
  int length_ = 0;                     // R + 1
  int pos_ = 0;                        // next write position in [0, length_)
  int seen_ = 0;                       // samples seen, saturating at length_
  Eigen::MatrixXd window_;             // 2 * length_ rows: each sample written twice, contiguous history
  std::vector<const double*> newest_;  // per channel, the newest sample in window_
};

/// Standardised output of every cascade at one sample given pointers to the newest
/// standardised sample of each channel (x'_p(n) at newest[p][0], x'_p(n - j) at newest[p][-j]).
/// Shared by predict() and StreamingPredictor so both sum in the same order.
double evaluate_standardized(const Model& model, const double* const* newest);

}  // namespace sumonav::pci
