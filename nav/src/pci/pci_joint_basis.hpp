#pragma once
// Joint least-squares refit of all accepted cascades' polynomials (Refit::joint; internal).
// Columns (the constant, then u_k^1 .. u_k^D of each accepted cascade) are orthonormalised
// incrementally by modified Gram-Schmidt with one reorthogonalisation pass ("twice is
// enough", Giraud et al. 2005); the residual is kept orthogonal to their span, and the
// coefficients of the raw columns come from back-substitution in the triangular factor.
// Memory: N doubles a kept column. (A blocked variant with two matrix products per cascade
// measured slower on the reference benchmark: the basis outgrows the cache either way.)

#include <Eigen/Core>
#include <vector>

namespace sumonav::pci::detail {

class JointBasis {
 public:
  /// Adds a raw column belonging to (cascade, degree); cascade -1 is the model constant.
  /// Projects it out of `residual`. Columns (nearly) in the span of earlier ones are dropped.
  void add(const Eigen::VectorXd& raw, int cascade, int degree, Eigen::VectorXd& residual);

  /// Least-squares coefficient of every column added (0 for dropped ones), in the order added.
  struct Coefficient {
    int cascade;
    int degree;
    double value;
  };
  std::vector<Coefficient> coefficients() const;

 private:
  std::vector<Eigen::VectorXd> q_;  // orthonormal columns kept
  std::vector<Eigen::VectorXd> r_;  // r_[k]: coefficients of kept raw column k on q_0..q_k
  std::vector<double> qty_;         // q_k . target
  struct Column {
    int cascade;
    int degree;
    int kept;  // index into q_, or -1 when dropped
  };
  std::vector<Column> columns_;
};

}  // namespace sumonav::pci::detail
