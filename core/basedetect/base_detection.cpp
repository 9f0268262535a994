#include "core/basedetect/base_detection.h"

#include "core/basedetect/ceres_refine.h"
#include "core/basedetect/hole_frames.h"
#include "core/common/format.h"
#include "core/common/text.h"
#include "core/geometry/gaussian_radius.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>

namespace drillcal {

namespace {

struct Matched {
  std::string id;
  Eigen::Vector3d nominal, measured;
  std::optional<Eigen::Vector3d> n_nominal, n_measured;
  double weight = 1;
  HoleRole role = HoleRole::kFit;
};

std::string Fmt(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[400];
  std::snprintf(buf, sizeof(buf), fmt, a, b, c);
  return buf;
}

// `nominal`: the nominal list, else the measured one (two templates: the word is translated).
Status ValidateList(const HoleList& holes, bool nominal) {
  std::set<std::string> seen;
  for (const auto& h : holes) {
    const std::string where =
        Format(nominal ? DRILLCAL_TEXT("nominal hole '%s'") : DRILLCAL_TEXT("measured hole '%s'"),
               h.id.c_str());
    if (h.id.empty())
      return MakeError(ErrorCode::kInvalidArgument,
                       nominal ? DRILLCAL_TEXT("nominal list has a hole without id")
                               : DRILLCAL_TEXT("measured list has a hole without id"));
    if (!seen.insert(h.id).second)
      return MakeError(ErrorCode::kInvalidArgument,
                       Format(nominal ? DRILLCAL_TEXT("nominal list has duplicate id '%s'")
                                      : DRILLCAL_TEXT("measured list has duplicate id '%s'"),
                              h.id.c_str()));
    if (!h.p_mm.allFinite())
      return MakeError(ErrorCode::kInvalidArgument,
                       where + DRILLCAL_TEXT(" has a non-finite coordinate"));
    if (!(std::isfinite(h.weight) && h.weight > 0))
      return MakeError(ErrorCode::kInvalidArgument,
                       where + DRILLCAL_TEXT(" has a weight that is not a positive number"));
    if (h.normal) {
      if (!h.normal->allFinite())
        return MakeError(ErrorCode::kInvalidArgument,
                         where + DRILLCAL_TEXT(" has a non-finite normal"));
      if (std::abs(h.normal->norm() - 1.0) > 1e-3) {
        return MakeError(ErrorCode::kInvalidArgument,
                         where + Fmt(DRILLCAL_TEXT(" has a normal of length %.6f; give a unit "
                                                   "vector"),
                                     h.normal->norm()));
      }
    }
  }
  return Ok{};
}

Result<std::vector<Matched>> Match(const HoleList& nominal, const HoleList& measured) {
  if (auto s = ValidateList(nominal, true); !s) return s.error();
  if (auto s = ValidateList(measured, false); !s) return s.error();
  std::vector<Matched> out;
  std::vector<std::string> unmeasured;
  for (const auto& n : nominal) {
    auto it =
        std::find_if(measured.begin(), measured.end(), [&](const Hole& m) { return m.id == n.id; });
    if (it == measured.end()) {
      unmeasured.push_back(n.id);
      continue;
    }
    Matched m;
    m.id = n.id;
    m.nominal = n.p_mm;
    m.measured = it->p_mm;
    if (n.normal) m.n_nominal = n.normal->normalized();
    if (it->normal) m.n_measured = it->normal->normalized();
    m.weight = n.weight * it->weight;
    m.role = (n.role == HoleRole::kCheck || it->role == HoleRole::kCheck) ? HoleRole::kCheck
                                                                          : HoleRole::kFit;
    out.push_back(m);
  }
  for (const auto& m : measured) {
    if (std::none_of(nominal.begin(), nominal.end(), [&](const Hole& n) { return n.id == m.id; })) {
      return MakeError(ErrorCode::kNotFound,
                       Format(DRILLCAL_TEXT("measured hole '%s' has no nominal hole with that id"),
                              m.id.c_str()));
    }
  }
  if (!unmeasured.empty()) {
    std::string list;
    for (const auto& id : unmeasured) list += (list.empty() ? "" : ", ") + id;
    return MakeError(ErrorCode::kNotFound,
                     Format(DRILLCAL_TEXT("nominal hole(s) %s were not measured"), list.c_str()));
  }
  return out;
}

// The estimator itself; `fit` lists indices of the holes that determine C.
Result<Rigid3> Estimate(BaseMethod method, const std::vector<Matched>& m,
                        const std::vector<size_t>& fit, const BaseDetectionOptions& o,
                        std::vector<double>* eff_weights, int* iterations,
                        std::string* note = nullptr) {
  switch (method) {
    case BaseMethod::kDirect: {
      auto fn = ThreeHoleFrame(m[fit[0]].nominal, m[fit[1]].nominal, m[fit[2]].nominal);
      if (!fn)
        return MakeError(fn.error().code, DRILLCAL_TEXT("nominal holes: ") + fn.error().message);
      auto fa = ThreeHoleFrame(m[fit[0]].measured, m[fit[1]].measured, m[fit[2]].measured);
      if (!fa)
        return MakeError(fa.error().code, DRILLCAL_TEXT("measured holes: ") + fa.error().message);
      return Rigid3(*fa * fn->inverse());
    }
    case BaseMethod::kTwoHole: {
      auto fn = TwoHoleFrame(m[fit[0]].nominal, m[fit[1]].nominal, *m[fit[0]].n_nominal);
      if (!fn)
        return MakeError(fn.error().code, DRILLCAL_TEXT("nominal holes: ") + fn.error().message);
      auto fa = TwoHoleFrame(m[fit[0]].measured, m[fit[1]].measured, *m[fit[0]].n_measured);
      if (!fa)
        return MakeError(fa.error().code, DRILLCAL_TEXT("measured holes: ") + fa.error().message);
      return Rigid3(*fa * fn->inverse());
    }
    case BaseMethod::kLeastSquares: {
      std::vector<Eigen::Vector3d> p, q;
      std::vector<double> w;
      for (size_t i : fit) {
        p.push_back(m[i].nominal);
        q.push_back(m[i].measured);
        w.push_back(m[i].weight);
      }
      auto closed = FitRigidWeighted(p, q, w);
      if (!closed || !o.ceres_refine) {
        if (eff_weights) *eff_weights = w;
        return closed;
      }
      const CeresRefineResult r = RefineRigidCeres(p, q, w, *closed, o.loss, o.loss_scale_mm);
      if (iterations) *iterations = r.iterations;
      if (!r.converged) {
        // Not a minimum Ceres could confirm: the closed-form least-squares fit is kept, and said.
        if (note) {
          // The loss is a name (Huber, Cauchy) or none; the solver's termination stays English.
          *note = o.loss == RobustLoss::kNone
                      ? Format(DRILLCAL_TEXT("the Ceres refinement (no loss) stopped after %d "
                                             "iterations without converging (%s): the frame is "
                                             "the plain least-squares fit"),
                               r.iterations, r.termination.c_str())
                      : Format(DRILLCAL_TEXT("the Ceres refinement (%s loss) stopped after %d "
                                             "iterations without converging (%s): the frame is "
                                             "the plain least-squares fit"),
                               o.loss == RobustLoss::kHuber ? "Huber" : "Cauchy", r.iterations,
                               r.termination.c_str());
        }
        if (eff_weights) *eff_weights = w;
        return closed;
      }
      if (eff_weights) *eff_weights = r.effective_weights;
      return r.q_from_p;
    }
  }
  return MakeError(ErrorCode::kInternal, "unknown method");
}

// [t; r] of C' * C^-1 (mm, rad).
Eigen::Matrix<double, 6, 1> Delta(const Rigid3& c_new, const Rigid3& c) {
  const Rigid3 d = c_new * c.inverse();
  Eigen::Matrix<double, 6, 1> v;
  v << d.translation(), RotationVectorFromRotation(d.linear());
  return v;
}

void AddConditioningWarnings(const std::vector<Matched>& m, const std::vector<size_t>& fit,
                             BaseMethod method, const BaseDetectionOptions& o,
                             std::vector<std::string>* warnings) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t i : fit) c += m[i].nominal;
  c /= static_cast<double>(fit.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t i : fit) cov += (m[i].nominal - c) * (m[i].nominal - c).transpose();
  cov /= static_cast<double>(fit.size());
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov);
  const Eigen::Vector3d s = svd.singularValues().cwiseMax(0).cwiseSqrt();  // rms extents
  const double spread = std::sqrt(s.squaredNorm());
  if (method != BaseMethod::kTwoHole && s(0) > 0 && s(1) / s(0) < o.collinearity_warn) {
    warnings->push_back(
        Fmt(DRILLCAL_TEXT("the fit holes are nearly collinear (width/length %.3f): the rotation "
                          "about the line through them is poorly determined; add a hole off that "
                          "line"),
            s(1) / s(0)));
  }
  if (spread > 0 && c.norm() / spread > o.lever_arm_warn) {
    warnings->push_back(
        Fmt(DRILLCAL_TEXT(
                "the fit holes are clustered (rms spread %.1f mm) %.0f mm from the robot base "
                "origin (lever arm %.0f:1): the X, Y, Z of the frame are a long "
                "extrapolation and vary strongly with tiny rotation changes; judge it by "
                "the residuals and predicted errors at the program's holes"),
            spread, c.norm(), c.norm() / spread));
  }
  if (method == BaseMethod::kTwoHole) {
    warnings->push_back(
        DRILLCAL_TEXT("two-hole method: the rotation about the P1 normal rests on P1->P2 alone and "
                      "the tilt on one measured normal; use three holes when the part allows it"));
  }
}

// P(chi2_dof >= x).
double ChiSquareSurvival(double x, int dof) {
  if (!(x > 0)) return 1.0;
  boost::math::chi_squared_distribution<double> d(dof);
  return boost::math::cdf(boost::math::complement(d, x));
}

// Covariance of the fit holes' measured coordinates (3F x 3F, fit order) from one covariance over
// `ids`; an error names a fit hole the covariance has no rows for.
Result<Eigen::MatrixXd> FitBlock(const Eigen::MatrixXd& full, const std::vector<std::string>& ids,
                                 const std::vector<Matched>& m, const std::vector<size_t>& fit) {
  std::vector<int> row(fit.size(), -1);
  for (size_t k = 0; k < fit.size(); ++k) {
    for (size_t i = 0; i < ids.size(); ++i) {
      if (ids[i] == m[fit[k]].id) row[k] = static_cast<int>(i);
    }
    if (row[k] < 0)
      return MakeError(ErrorCode::kInvalidArgument,
                       Format(DRILLCAL_TEXT("the hole covariance has no rows for fit hole '%s'"),
                              m[fit[k]].id.c_str()));
  }
  const int n = static_cast<int>(fit.size());
  Eigen::MatrixXd out(3 * n, 3 * n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b)
      out.block<3, 3>(3 * a, 3 * b) = full.block<3, 3>(3 * row[a], 3 * row[b]);
  }
  return out;
}

// Frame covariance, program-hole errors, budget and residual test (linear propagation of the
// estimator: its Jacobian by central differences w.r.t. every measured input it uses).
Status AddCovariance(const std::vector<Matched>& m, const std::vector<size_t>& fit,
                     const std::vector<double>& eff_w, const Rigid3& c,
                     const BaseDetectionOptions& options, BaseDetectionSummary* s) {
  const double h = 1e-4;  // mm (and rad for normals)
  BaseDetectionOptions lin = options;
  // Linearise the robust fit as a weighted fit with its final effective weights.
  std::vector<Matched> base = m;
  if (options.method == BaseMethod::kLeastSquares) {
    lin.ceres_refine = false;
    lin.loss = RobustLoss::kNone;
    for (size_t k = 0; k < fit.size(); ++k) base[fit[k]].weight = std::max(eff_w[k], 1e-12);
  }
  const bool with_normal = options.method == BaseMethod::kTwoHole && options.normal_sigma_deg > 0;
  const int nf = static_cast<int>(fit.size());
  const int n_in = 3 * nf + (with_normal ? 2 : 0);
  auto fail = [&] {
    s->warnings.push_back(DRILLCAL_TEXT(
        "the covariance could not be computed: the geometry is too close to degenerate"));
    return Status(Ok{});
  };
  // J: d[t, r](frame) / d input, 6 x n_in.
  Eigen::MatrixXd jac(6, n_in);
  auto jac_col = [&](auto perturb) -> std::optional<Eigen::Matrix<double, 6, 1>> {
    std::vector<Matched> plus = base, minus = base;
    perturb(plus, +h);
    perturb(minus, -h);
    auto cp = Estimate(options.method, plus, fit, lin, nullptr, nullptr);
    auto cm = Estimate(options.method, minus, fit, lin, nullptr, nullptr);
    if (!cp || !cm) return std::nullopt;
    return Eigen::Matrix<double, 6, 1>((Delta(*cp, c) - Delta(*cm, c)) / (2 * h));
  };
  for (int k = 0; k < nf; ++k) {
    for (int a = 0; a < 3; ++a) {
      auto col =
          jac_col([&](std::vector<Matched>& v, double step) { v[fit[k]].measured(a) += step; });
      if (!col) return fail();
      jac.col(3 * k + a) = *col;
    }
  }
  if (with_normal) {
    const Eigen::Vector3d n = *m[fit[0]].n_measured;
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    int col_index = 3 * nf;
    for (const Eigen::Vector3d& dir : {u, v}) {
      auto col = jac_col([&](std::vector<Matched>& vv, double step) {
        vv[fit[0]].n_measured = (n + step * dir).normalized();
      });
      if (!col) return fail();
      jac.col(col_index++) = *col;
    }
  }

  // The input covariance, as named parts (their sum is the total).
  struct Part {
    BudgetLine line;
    Eigen::MatrixXd in;  // n_in x n_in
    // A field (CommonFieldContribution): its measured-hole rows of the fit holes, 3 nf x 9.
    const CommonFieldContribution* field = nullptr;
    Eigen::MatrixXd field_fit;
    double dof = 0;  // degrees of freedom of an estimated input (0: declared, known)
  };
  std::vector<Part> parts;
  if (options.hole_covariance) {
    const auto& ids = options.hole_covariance->ids;
    for (const auto& f : options.hole_covariance->fields) {
      Part part;
      part.line.input = f.input;
      part.line.source = f.source;
      part.line.common = true;
      part.field = &f;
      part.field_fit = Eigen::MatrixXd::Zero(3 * nf, 9);
      for (int k = 0; k < nf; ++k) {
        const auto at = std::find(ids.begin(), ids.end(), m[fit[k]].id);
        if (at == ids.end())
          return MakeError(
              ErrorCode::kInvalidArgument,
              Format(DRILLCAL_TEXT("the hole covariance has no rows for fit hole '%s'"),
                     m[fit[k]].id.c_str()));
        part.field_fit.block(3 * k, 0, 3, 9) = f.holes.block(3 * (at - ids.begin()), 0, 3, 9);
      }
      part.in = Eigen::MatrixXd::Zero(n_in, n_in);
      part.in.topLeftCorner(3 * nf, 3 * nf) =
          f.sigma * f.sigma * part.field_fit * part.field_fit.transpose();
      parts.push_back(std::move(part));
    }
  }
  if (options.hole_covariance) {
    for (const auto& p : options.hole_covariance->parts) {
      auto block = FitBlock(p.mm2, options.hole_covariance->ids, m, fit);
      if (!block) return block.error();
      Part part;
      part.line.input = p.input;
      part.line.source = p.source;
      part.line.common = p.common;
      part.in = Eigen::MatrixXd::Zero(n_in, n_in);
      part.in.topLeftCorner(3 * nf, 3 * nf) = *block;
      parts.push_back(std::move(part));
    }
  } else {
    Part part;
    part.line.input = "measured hole position (typed-in per-axis value)";
    part.line.source = "hole_sigma_mm = " + Fmt("%.4g mm", options.hole_sigma_mm);
    part.in = Eigen::MatrixXd::Zero(n_in, n_in);
    part.in.topLeftCorner(3 * nf, 3 * nf)
        .diagonal()
        .setConstant(options.hole_sigma_mm * options.hole_sigma_mm);
    parts.push_back(std::move(part));
  }
  if (with_normal) {
    Part part;
    part.line.input = Format(DRILLCAL_TEXT("surface normal at %s"), m[fit[0]].id.c_str());
    part.line.source = "normal_sigma_deg = " + Fmt("%.4g deg", options.normal_sigma_deg);
    part.in = Eigen::MatrixXd::Zero(n_in, n_in);
    part.dof = options.normal_dof;
    const double sr = DegToRad(options.normal_sigma_deg);
    part.in.bottomRightCorner(2, 2).diagonal().setConstant(sr * sr);
    parts.push_back(std::move(part));
  }
  Eigen::MatrixXd sigma_in = Eigen::MatrixXd::Zero(n_in, n_in);
  for (const auto& p : parts) sigma_in += p.in;
  const Eigen::Matrix<double, 6, 6> cov = jac * sigma_in * jac.transpose();

  // How a program hole t (where the frame puts it: c t) moves with the frame's (dt, dtheta).
  auto target_jacobian = [&](const Eigen::Vector3d& t) {
    Eigen::Matrix<double, 3, 6> j;
    j << Eigen::Matrix3d::Identity(), -Skew(c * t);
    return j;
  };
  auto at_target = [&](const Eigen::Vector3d& t, const Eigen::Matrix<double, 6, 6>& frame_cov) {
    const Eigen::Matrix<double, 3, 6> j = target_jacobian(t);
    return Eigen::Matrix3d(j * frame_cov * j.transpose());
  };
  // One part's covariance at a program hole: through the frame, and for a field also where the
  // drill lands (the frame's response and the field at the drill point are one input, so they
  // are added before squaring: the field's rigid part cancels).
  auto part_at_target = [&](const Eigen::Vector3d& t, const Part& p) -> Eigen::Matrix3d {
    if (!p.field) return at_target(t, jac * p.in * jac.transpose());
    const Eigen::Matrix<double, 3, 9> mm =
        target_jacobian(t) * jac.leftCols(3 * nf) * p.field_fit + p.field->AtDrillPoint(c * t);
    return p.field->sigma * p.field->sigma * mm * mm.transpose();
  };
  Eigen::MatrixXd sigma_frame_only = Eigen::MatrixXd::Zero(n_in, n_in);
  for (const auto& p : parts)
    if (!p.field) sigma_frame_only += p.in;
  const Eigen::Matrix<double, 6, 6> cov_frame_only = jac * sigma_frame_only * jac.transpose();
  const double form_var = options.target_form_sigma_mm * options.target_form_sigma_mm;
  double worst = -1, worst_trace = 0;
  for (size_t k = 0; k < options.targets_nominal.size(); ++k) {
    const Eigen::Vector3d& t = options.targets_nominal[k];
    Eigen::Matrix3d ct = at_target(t, cov_frame_only);
    for (const auto& p : parts)
      if (p.field) ct += part_at_target(t, p);
    ct += form_var * Eigen::Matrix3d::Identity();  // the hole's own form, not through the frame
    TargetError te;
    te.p_nominal_mm = t;
    te.sigma_xyz_mm = ct.diagonal().cwiseMax(0).cwiseSqrt();
    te.sigma_norm_mm = std::sqrt(std::max(0.0, ct.trace()));
    // An estimated input (the plane fit's normal) widens the 95 % radius by its share of the
    // variance there (Welch-Satterthwaite), as a t factor widens a 1-D interval.
    std::vector<double> v, dof;
    for (const auto& p : parts)
      if (p.dof > 0) {
        v.push_back(part_at_target(t, p).trace());
        dof.push_back(p.dof);
      }
    v.push_back(ct.trace() - std::accumulate(v.begin(), v.end(), 0.0));  // the known rest
    dof.push_back(0);
    const double nu = EffectiveDegreesOfFreedom(v.data(), dof.data(), static_cast<int>(v.size()));
    te.radius95_mm = GaussianRadius(ct, 0.95) * EstimatedScaleRadiusFactor(nu, 2, 0.95);
    te.radius99_mm = GaussianRadius(ct, 0.99) * EstimatedScaleRadiusFactor(nu, 2, 0.99);
    te.cov_mm2 = ct;
    s->target_errors.push_back(te);
    if (te.sigma_norm_mm > worst) {
      worst = te.sigma_norm_mm;
      worst_trace = ct.trace();
      s->budget_target = static_cast<int>(k);
    }
  }
  if (s->budget_target >= 0) {
    const Eigen::Vector3d& t = options.targets_nominal[s->budget_target];
    const double total = worst_trace;
    for (const auto& p : parts) {
      BudgetLine line = p.line;
      const double v = std::max(0.0, part_at_target(t, p).trace());
      line.sigma_norm_mm = std::sqrt(v);
      line.share = total > 0 ? v / total : 0;
      s->budget.push_back(line);
    }
    if (form_var > 0) {
      BudgetLine line;
      line.input = "part form at the program hole (declared)";
      line.source =
          "program_hole_form_mm: " + std::to_string(options.target_form_sigma_mm) + " mm per axis";
      line.sigma_norm_mm = std::sqrt(3 * form_var);
      line.share = total > 0 ? 3 * form_var / total : 0;
      s->budget.push_back(line);
    }
    std::stable_sort(s->budget.begin(), s->budget.end(),
                     [](const BudgetLine& a, const BudgetLine& b) { return a.share > b.share; });
  }

  // Residual test: r = measured - C(inputs) * nominal over the fit holes; Cov(r) = A S A' with
  // A = [I 0] - G J, G = d(C n_i)/d[t, r] = [I, -[C n_i]x].
  {
    Eigen::VectorXd r(3 * nf);
    Eigen::MatrixXd g(3 * nf, 6);
    for (int k = 0; k < nf; ++k) {
      const Eigen::Vector3d cn = c * m[fit[k]].nominal;
      r.segment<3>(3 * k) = m[fit[k]].measured - cn;
      g.block<3, 3>(3 * k, 0) = Eigen::Matrix3d::Identity();
      g.block<3, 3>(3 * k, 3) = -Skew(cn);
    }
    Eigen::MatrixXd a = -g * jac;
    a.leftCols(3 * nf) += Eigen::MatrixXd::Identity(3 * nf, 3 * nf);
    const Eigen::MatrixXd cr = a * sigma_in * a.transpose();
    // Degrees of freedom of the residuals: lsq 3 N - 6; direct: the 3 coordinates of P2 and P3
    // the frame does not fix; two-hole: the P1-P2 distance. Cov(r) has that rank; its other
    // eigenvalues are zero up to the Jacobian's rounding, so the largest `dof` are used.
    int dof = 0;
    switch (options.method) {
      case BaseMethod::kLeastSquares:
        dof = 3 * nf - 6;
        break;
      case BaseMethod::kDirect:
        dof = 3;
        break;
      case BaseMethod::kTwoHole:
        dof = 1;
        break;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (cr + cr.transpose()));
    const Eigen::Index dim = es.eigenvalues().size();
    if (dof > 0 && dof <= dim && es.eigenvalues()(dim - 1) > 0) {
      ResidualTest test;
      double chi = 0;
      for (Eigen::Index i = dim - dof; i < dim; ++i) {
        const double l = es.eigenvalues()(i);
        if (!(l > 0)) continue;
        const double proj = es.eigenvectors().col(i).dot(r);
        chi += proj * proj / l;
        ++test.dof;
      }
      if (test.dof > 0) {
        test.chi_square = chi;
        test.variance_factor = chi / test.dof;
        test.p_value = ChiSquareSurvival(chi, test.dof);
        s->residual_test = test;
      }
    }
    // Per hole (least squares, 4+ holes: with 3 the frame absorbs a single hole's error into all
    // three): its residual against its own 3x3 block of Cov(r).
    if (options.method == BaseMethod::kLeastSquares && nf >= 4) {
      for (int k = 0; k < nf; ++k) {
        const Eigen::Matrix3d block = cr.block<3, 3>(3 * k, 3 * k);
        const Eigen::Vector3d rk = r.segment<3>(3 * k);
        const Eigen::LDLT<Eigen::Matrix3d> ldlt(0.5 * (block + block.transpose()));
        if (ldlt.info() != Eigen::Success || !(block.trace() > 0)) continue;
        const double chi_k = rk.dot(ldlt.solve(rk));
        if (!std::isfinite(chi_k) || chi_k < 0) continue;
        for (HoleResidual& hr : s->residuals) {
          if (hr.id != m[fit[k]].id) continue;
          hr.normalised = std::sqrt(chi_k / 3.0);
          hr.p_value = ChiSquareSurvival(chi_k, 3);
        }
      }
    }
  }

  Eigen::Matrix<double, 6, 6> scale = Eigen::Matrix<double, 6, 6>::Identity();
  for (int k = 3; k < 6; ++k) scale(k, k) = 180.0 / kPi;
  s->covariance = scale * cov * scale;
  return Ok{};
}

}  // namespace

std::vector<NamedPoint> PartPoints(const HoleList& datum,
                                   const std::vector<Eigen::Vector3d>& program) {
  std::vector<NamedPoint> out;
  for (const Hole& h : datum)
    out.push_back({Format(DRILLCAL_TEXT("datum hole %s"), h.id.c_str()), h.p_mm});
  for (size_t k = 0; k < program.size(); ++k)
    out.push_back({Format(DRILLCAL_TEXT("program hole %zu"), k + 1), program[k]});
  return out;
}

Result<BaseDetectionSummary> DetectBase(const HoleList& nominal, const HoleList& measured,
                                        const BaseDetectionOptions& options) {
  if (auto s = options.Validate(); !s) return s.error();
  auto matched_or = Match(nominal, measured);
  if (!matched_or) return matched_or.error();
  const std::vector<Matched>& m = *matched_or;

  // Which holes determine C.
  std::vector<size_t> fit;
  switch (options.method) {
    case BaseMethod::kDirect:
      if (m.size() < 3)
        return MakeError(
            ErrorCode::kDegenerateGeometry,
            Format(DRILLCAL_TEXT("the direct method needs three holes P1, P2, P3; got %zu"),
                   m.size()));
      fit = {0, 1, 2};
      break;
    case BaseMethod::kTwoHole:
      if (m.size() < 2)
        return MakeError(
            ErrorCode::kDegenerateGeometry,
            Format(DRILLCAL_TEXT("the two-hole method needs two holes P1, P2; got %zu"), m.size()));
      if (!m[0].n_nominal)
        return MakeError(
            ErrorCode::kInvalidArgument,
            Format(DRILLCAL_TEXT("the two-hole method needs the nominal surface normal at '%s'"),
                   m[0].id.c_str()));
      if (!m[0].n_measured)
        return MakeError(
            ErrorCode::kInvalidArgument,
            Format(DRILLCAL_TEXT("the two-hole method needs the measured surface normal at '%s'"),
                   m[0].id.c_str()));
      fit = {0, 1};
      break;
    case BaseMethod::kLeastSquares:
      for (size_t i = 0; i < m.size(); ++i) {
        if (m[i].role == HoleRole::kFit) fit.push_back(i);
      }
      if (fit.size() < 3)
        return MakeError(
            ErrorCode::kDegenerateGeometry,
            Format(DRILLCAL_TEXT("least squares needs at least three fit holes; got %zu"),
                   fit.size()));
      break;
  }

  std::vector<double> eff_w;
  int iterations = 0;
  std::string ceres_note;
  auto c_or = Estimate(options.method, m, fit, options, &eff_w, &iterations, &ceres_note);
  if (!c_or) return c_or.error();

  BaseDetectionSummary s;
  s.method = options.method;
  s.actual_from_nominal = *c_or;
  s.ceres_iterations = iterations;
  if (!ceres_note.empty()) s.warnings.push_back(ceres_note);
  const Rigid3& c = s.actual_from_nominal;

  std::vector<bool> in_fit(m.size(), false);
  for (size_t i : fit) in_fit[i] = true;
  double ss = 0, css = 0;
  for (size_t i = 0; i < m.size(); ++i) {
    HoleResidual r;
    r.id = m[i].id;
    r.role = in_fit[i] ? HoleRole::kFit : HoleRole::kCheck;
    r.d_mm = m[i].measured - c * m[i].nominal;
    r.norm_mm = r.d_mm.norm();
    if (in_fit[i]) {
      s.fit_ids.push_back(r.id);
      ss += r.norm_mm * r.norm_mm;
      s.max_mm = std::max(s.max_mm, r.norm_mm);
      s.residuals.push_back(r);
    } else {
      css += r.norm_mm * r.norm_mm;
      s.check_max_mm = std::max(s.check_max_mm, r.norm_mm);
      s.check_residuals.push_back(r);
    }
  }
  s.rms_mm = std::sqrt(ss / static_cast<double>(s.residuals.size()));
  if (!s.check_residuals.empty())
    s.check_rms_mm = std::sqrt(css / static_cast<double>(s.check_residuals.size()));

  for (size_t i = 0; i < m.size(); ++i) {
    for (size_t j = i + 1; j < m.size(); ++j) {
      DistanceCheck d;
      d.id_a = m[i].id;
      d.id_b = m[j].id;
      d.nominal_mm = (m[i].nominal - m[j].nominal).norm();
      d.measured_mm = (m[i].measured - m[j].measured).norm();
      d.diff_mm = d.measured_mm - d.nominal_mm;
      s.distances.push_back(d);
    }
  }

  // How far C moves the part where it matters: at its datum holes and program holes (|t| of C is
  // its displacement at the robot-base origin, metres away: 1 deg there reads 52 mm at 3 m).
  s.part_shift = LargestShift(c, PartPoints(nominal, options.targets_nominal));

  AddConditioningWarnings(m, fit, options.method, options, &s.warnings);

  if (options.hole_sigma_mm > 0 || options.hole_covariance) {
    if (auto st = AddCovariance(m, fit, eff_w, c, options, &s); !st) return st.error();
  }
  return s;
}

}  // namespace drillcal
