#include "core/workflow/hole_review.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/export/export_text.h"

#include <Eigen/Cholesky>
#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>
#include <cmath>

namespace drillcal::workflow {

namespace {

const HoleResidual* Find(const std::vector<HoleResidual>& v, const std::string& id) {
  auto it = std::find_if(v.begin(), v.end(), [&](const HoleResidual& r) { return r.id == id; });
  return it == v.end() ? nullptr : &*it;
}

// The holes' covariance the frame was solved with: the budget's total (summed once per run), else
// the typed-in per-axis sigma.
class HoleCovariances {
 public:
  explicit HoleCovariances(const BaseDetectionOptions* o) : options_(o) {
    if (o != nullptr && o->hole_covariance) total_ = o->hole_covariance->Total();
  }
  // The hole's 3x3 block, or nullopt when neither is known.
  std::optional<Eigen::Matrix3d> Of(const std::string& id) const {
    if (options_ == nullptr) return std::nullopt;
    if (options_->hole_covariance) {
      const auto& ids = options_->hole_covariance->ids;
      auto it = std::find(ids.begin(), ids.end(), id);
      const Eigen::Index k = 3 * static_cast<Eigen::Index>(it - ids.begin());
      if (it != ids.end() && total_.rows() >= k + 3)
        return Eigen::Matrix3d(total_.block<3, 3>(k, k));
    }
    const double s = options_->hole_sigma_mm;
    if (s > 0) return Eigen::Matrix3d(Eigen::Matrix3d::Identity() * s * s);
    return std::nullopt;
  }

 private:
  const BaseDetectionOptions* options_;
  Eigen::MatrixXd total_;
};

double ChiSquare3Tail(double q) {
  if (!(q > 0) || !std::isfinite(q)) return std::isfinite(q) ? 1.0 : 0.0;
  return boost::math::cdf(boost::math::complement(boost::math::chi_squared(3), q));
}

}  // namespace

std::optional<BaseMethod> ReviewMethod(const BaseRun& run) {
  for (BaseMethod m : {BaseMethod::kLeastSquares, BaseMethod::kDirect, BaseMethod::kTwoHole})
    if (run.result.frames.count(m)) return m;
  return std::nullopt;
}

std::vector<HoleReview> ReviewHoles(const BaseRun& run) {
  std::vector<HoleReview> out;
  const std::optional<BaseMethod> method = ReviewMethod(run);
  const BaseDetectionSummary* frame = method ? &run.result.frames.at(*method) : nullptr;
  const BaseDetectionOptions* options = nullptr;
  if (method) {
    auto o = run.result.options.find(*method);
    if (o != run.result.options.end()) options = &o->second;
  }
  const HoleCovariances cov(options);
  for (const DatumMeasurement& d : run.result.holes) {
    HoleReview h;
    h.id = d.id;
    h.measurement_id = d.measurement_id;
    h.remeasured = d.supersedes > 0;
    auto nominal = std::find_if(run.nominal_holes.begin(), run.nominal_holes.end(),
                                [&](const Hole& n) { return n.id == d.id; });
    if (nominal != run.nominal_holes.end()) h.role = nominal->role;
    auto ex = run.result.excluded.find(d.id);
    h.excluded = ex != run.result.excluded.end();
    if (h.excluded) h.exclusion_reason = ex->second;
    const HoleResidual* r = nullptr;
    if (frame) {
      r = Find(frame->residuals, d.id);
      if (!r) r = Find(frame->check_residuals, d.id);
      if (!r) r = Find(frame->excluded_residuals, d.id);
    }
    // An exact fit (direct's P1-P3, two-hole's P1-P2) leaves a zero residual: nothing to judge.
    const bool fit_by_construction = frame && frame->method != BaseMethod::kLeastSquares &&
                                     r != nullptr && Find(frame->residuals, d.id) != nullptr;
    if (r && !fit_by_construction) {
      h.has_residual = true;
      h.residual_mm = r->norm_mm;
      if (r->normalised > 0) {  // the least-squares residual covariance (4+ fit holes)
        h.normalised = r->normalised;
        h.p_value = r->p_value;
        if (h.residual_mm > 0)  // the per-axis sigma that gives this normalised residual
          h.sigma_mm = h.residual_mm / (std::sqrt(3.0) * h.normalised);
      } else if (auto c = cov.Of(d.id)) {
        Eigen::LDLT<Eigen::Matrix3d> ldlt(*c);
        const double q = ldlt.info() == Eigen::Success ? r->d_mm.dot(ldlt.solve(r->d_mm)) : 0;
        h.normalised = std::sqrt(std::max(0.0, q) / 3.0);
        h.p_value = ChiSquare3Tail(q);
        h.sigma_mm = std::sqrt(c->trace() / 3.0);
      }
      h.envelope_share = h.normalised / kHoleEnvelopeSigma;
      if (h.envelope_share > 1.0) {
        h.flagged = true;
        h.reason = Format(
            DRILLCAL_TEXT(
                "its residual %.3f mm is %.1f times its predicted sigma (%.4f mm per axis), beyond "
                "the 3-sigma envelope (chance %.2g if it were measured as budgeted)"),
            h.residual_mm, h.normalised, h.sigma_mm, h.p_value);
      }
    }
    out.push_back(std::move(h));
  }
  std::stable_sort(out.begin(), out.end(), [](const HoleReview& a, const HoleReview& b) {
    if (a.has_residual != b.has_residual) return a.has_residual;
    return a.normalised > b.normalised;
  });
  return out;
}

namespace {
// The verdict in capitals, as the comparison line shows it.
const char* VerdictWord(Verdict v) {
  switch (v) {
    case Verdict::kGreen:
      return DRILLCAL_TEXT("GREEN");
    case Verdict::kAmber:
      return DRILLCAL_TEXT("AMBER");
    case Verdict::kRed:
      return DRILLCAL_TEXT("RED");
  }
  return "UNKNOWN";
}
}  // namespace

std::string CompareRuns(const BaseRun& before, const BaseRun& after) {
  std::string out =
      after.change.empty()
          ? Format(DRILLCAL_TEXT("Run %d against run %d"), after.number, before.number)
          : Format(DRILLCAL_TEXT("Run %d (%s) against run %d"), after.number, after.change.c_str(),
                   before.number);
  const std::optional<BaseMethod> m = ReviewMethod(after);
  if (!m || !before.result.frames.count(*m))
    return out + DRILLCAL_TEXT(": no frame of the same method to compare.");
  const BaseDetectionSummary& a = before.result.frames.at(*m);
  const BaseDetectionSummary& b = after.result.frames.at(*m);
  out += std::string(", ") + BaseMethodName(*m);
  std::vector<Eigen::Vector3d> points = after.program_holes;
  const char* where = DRILLCAL_TEXT("program holes");
  if (points.empty()) {
    for (const Hole& h : after.nominal_holes) points.push_back(h.p_mm);
    where = DRILLCAL_TEXT("datum holes");
  }
  double worst = 0, sum = 0;
  for (const Eigen::Vector3d& p : points) {
    const double d = (b.actual_from_nominal * p - a.actual_from_nominal * p).norm();
    worst = std::max(worst, d);
    sum += d;
  }
  if (!points.empty())
    out += Format(DRILLCAL_TEXT(": the frame moves the %d %s by up to %.4f mm (mean %.4f mm)"),
                  static_cast<int>(points.size()), where, worst, sum / points.size());
  out += Format(DRILLCAL_TEXT("; fit RMS %.4f -> %.4f mm"), a.rms_mm, b.rms_mm);
  auto worst_sigma = [](const BaseDetectionSummary& s) {
    double w = 0;
    for (const auto& t : s.target_errors) w = std::max(w, t.sigma_norm_mm);
    return w;
  };
  if (!a.target_errors.empty() && !b.target_errors.empty())
    out += Format(DRILLCAL_TEXT("; predicted error %.4f -> %.4f mm rms radial"), worst_sigma(a),
                  worst_sigma(b));
  auto va = before.result.acceptance.find(*m);
  auto vb = after.result.acceptance.find(*m);
  if (va != before.result.acceptance.end() && vb != after.result.acceptance.end())
    return out + Format(DRILLCAL_TEXT("; verdict %s -> %s."), VerdictWord(va->second.verdict),
                        VerdictWord(vb->second.verdict));
  return out + ".";
}

}  // namespace drillcal::workflow
