#include "ui/review/result_html.h"

#include "core/codec/json_codec.h"
#include "core/geometry/rotation.h"
#include "ui/number_text.h"
#include "ui/review/review_data.h"

#include "i18n/language.h"
#include <QCoreApplication>

#include <cmath>

namespace drillcal::ui::review {
namespace {

// The translation context of this file's texts.
struct ResultHtml {
  Q_DECLARE_TR_FUNCTIONS(ResultHtml)
};

QString Esc(const QString& s) { return s.toHtmlEscaped(); }

QString Esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

QString Row(const QStringList& cells, bool header = false) {
  QString out = QStringLiteral("<tr>");
  const QString tag = header ? QStringLiteral("th") : QStringLiteral("td");
  for (const auto& c : cells) out += QStringLiteral("<%1>%2</%1>").arg(tag, c);
  return out + QStringLiteral("</tr>");
}

QString Table(const QString& rows) {
  return QStringLiteral(
             "<table cellspacing='0' cellpadding='3' border='1' "
             "style='border-collapse:collapse; margin-bottom:8px'>") +
         rows + QStringLiteral("</table>");
}

QString FrameHtml(const Rigid3& c) {
  const XyzAbc f = XyzAbcFromRigid(c);
  return Table(
      Row({ResultHtml::tr("X (mm)"), ResultHtml::tr("Y (mm)"), ResultHtml::tr("Z (mm)"),
           ResultHtml::tr("A (deg)"), ResultHtml::tr("B (deg)"), ResultHtml::tr("C (deg)")},
          true) +
      Row({Num(f.x, 4), Num(f.y, 4), Num(f.z, 4), Num(f.a, 6), Num(f.b, 6), Num(f.c, 6)}));
}

QString ResidualRows(const std::vector<HoleResidual>& rs, const QString& role) {
  QString rows;
  for (const auto& r : rs) {
    rows += Row({Esc(r.id), role, Num(r.d_mm.x(), 4), Num(r.d_mm.y(), 4), Num(r.d_mm.z(), 4),
                 Num(r.norm_mm, 4)});
  }
  return rows;
}

QString BaseHtml(const BaseDetectionSummary& s) {
  QString h = ResultHtml::tr(
                  "<p><b>Compensation frame</b> actual_from_nominal (p_actual = C "
                  "&middot; p_nominal, robot base):</p>") +
              FrameHtml(s.actual_from_nominal);
  h += ResultHtml::tr("<p><b>Fit</b>: RMS %1 mm, max %2 mm over %3 hole(s)")
           .arg(Num(s.rms_mm, 4), Num(s.max_mm, 4))
           .arg(s.fit_ids.size());
  if (!s.check_residuals.empty())
    h += ResultHtml::tr("; check holes RMS %1 mm, max %2 mm")
             .arg(Num(s.check_rms_mm, 4), Num(s.check_max_mm, 4));
  if (s.ceres_iterations > 0) h += ResultHtml::tr("; %1 Ceres iterations").arg(s.ceres_iterations);
  h += QStringLiteral("</p>");
  h += ResultHtml::tr("<p><b>Per-hole residuals</b> (measured &minus; C &middot; nominal, mm)</p>");
  h += Table(Row({ResultHtml::tr("hole"), ResultHtml::tr("role"), "dx", "dy", "dz", "|d|"}, true) +
             ResidualRows(s.residuals, ResultHtml::tr("fit")) +
             ResidualRows(s.check_residuals, ResultHtml::tr("check")));
  if (!s.distances.empty()) {
    QString rows = Row({ResultHtml::tr("holes"), ResultHtml::tr("nominal (mm)"),
                        ResultHtml::tr("measured (mm)"), ResultHtml::tr("difference (mm)")},
                       true);
    for (const auto& d : s.distances) {
      rows += Row({Esc(d.id_a + "-" + d.id_b), Num(d.nominal_mm, 3), Num(d.measured_mm, 3),
                   Num(d.diff_mm, 4)});
    }
    h += ResultHtml::tr("<p><b>Inter-hole distances</b></p>") + Table(rows);
  }
  if (s.covariance) {
    const auto& c = *s.covariance;
    QStringList sig;
    for (int i = 0; i < 6; ++i) sig << Num(std::sqrt(std::max(0.0, c(i, i))), i < 3 ? 4 : 6);
    h += ResultHtml::tr(
             "<p><b>Uncertainty</b> of the frame (1 sigma; translation mm, rotation "
             "deg about base axes)</p>") +
         Table(Row({"tx", "ty", "tz", "rx", "ry", "rz"}, true) + Row(sig));
  } else {
    h += ResultHtml::tr("<p><b>Uncertainty</b>: not computed (no hole sigma given).</p>");
  }
  if (!s.target_errors.empty()) {
    QString rows = Row({ResultHtml::tr("program hole (nominal, mm)"), ResultHtml::tr("sigma x"),
                        ResultHtml::tr("sigma y"), ResultHtml::tr("sigma z"),
                        ResultHtml::tr("rms radial"), ResultHtml::tr("95 % radius")},
                       true);
    for (const auto& t : s.target_errors) {
      rows += Row({QStringLiteral("%1, %2, %3")
                       .arg(Num(t.p_nominal_mm.x(), 1), Num(t.p_nominal_mm.y(), 1),
                            Num(t.p_nominal_mm.z(), 1)),
                   Num(t.sigma_xyz_mm.x(), 4), Num(t.sigma_xyz_mm.y(), 4),
                   Num(t.sigma_xyz_mm.z(), 4), Num(t.sigma_norm_mm, 4),
                   t.radius95_mm > 0 ? Num(t.radius95_mm, 4) : QStringLiteral("-")});
    }
    h += ResultHtml::tr(
             "<p><b>Predicted error at the program's holes</b> (1 sigma per axis, "
             "rms radial, radius holding 95 %, mm)</p>") +
         Table(rows);
  }
  if (s.residual_test) {
    h += ResultHtml::tr(
             "<p>Residuals against the budget: chi&sup2; %1 on %2 dof, variance factor "
             "%3, p = %4</p>")
             .arg(Num(s.residual_test->chi_square, 2))
             .arg(s.residual_test->dof)
             .arg(Num(s.residual_test->variance_factor, 2), Num(s.residual_test->p_value, 3));
  }
  if (!s.budget.empty()) {
    QString rows = Row({ResultHtml::tr("budget input (at the worst program hole)"),
                        ResultHtml::tr("share"), ResultHtml::tr("u mm"), ResultHtml::tr("from")},
                       true);
    for (const auto& b : s.budget) {
      rows += Row(
          {Esc(i18n::CoreText(b.input)) + (b.common ? ResultHtml::tr(" (all holes)") : QString()),
           Num(100 * b.share, 1) + " %", Num(b.sigma_norm_mm, 4), Esc(i18n::CoreText(b.source))});
    }
    h += ResultHtml::tr("<p><b>Uncertainty budget</b></p>") + Table(rows);
  }
  for (const auto& w : s.warnings)
    h += QStringLiteral("<p>&#9888; %1</p>").arg(Esc(i18n::CoreText(w)));
  return h;
}

template <typename T>
std::optional<T> Field(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) return std::nullopt;
  auto v = codec::FromJson<T>(j[key], key);
  if (!v) return std::nullopt;
  return *v;
}

QString PositionHtml(const nlohmann::json& j) {
  QString h;
  if (auto s = Field<PlateScaleSummary>(j, "scale")) {
    h += ResultHtml::tr("<p><b>Pixel scale</b> %1 px/mm (1 sigma %2), pair RMS %3 px</p>")
             .arg(Num(s->px_per_mm, 4), Num(s->sigma_px_per_mm, 4), Num(s->rms_px, 3));
    QString rows = Row({ResultHtml::tr("holes"), ResultHtml::tr("nominal (mm)"),
                        ResultHtml::tr("measured (px)"), ResultHtml::tr("residual (px)")},
                       true);
    for (const auto& p : s->pairs)
      rows += Row({Esc(p.id_a + "-" + p.id_b), Num(p.nominal_mm, 3), Num(p.measured_px, 2),
                   Num(p.residual_px, 3)});
    h += Table(rows);
  }
  if (auto p = Field<PositionCalibrationSummary>(j, "position")) {
    h += ResultHtml::tr(
             "<p><b>Spindle position</b> (visual mm) x %1, y %2 (1 sigma %3); equation "
             "1 gives x %4, y %5; plate rotation %6 deg; RMS %7 mm</p>")
             .arg(Num(p->spindle_in_visual_mm.x(), 4), Num(p->spindle_in_visual_mm.y(), 4),
                  Num(p->sigma_spindle_mm, 4), Num(p->equation1_mm.x(), 4),
                  Num(p->equation1_mm.y(), 4), Num(p->plate_rotation_deg, 3), Num(p->rms_mm, 4));
    QString rows =
        Row({ResultHtml::tr("hole"), ResultHtml::tr("dx (mm)"), ResultHtml::tr("dy (mm)")}, true);
    for (const auto& [id, d] : p->hole_residuals_mm)
      rows += Row({Esc(id), Num(d.x(), 4), Num(d.y(), 4)});
    h += Table(rows);
  }
  return h;
}

QString DirectionHtml(const nlohmann::json& j) {
  QString h;
  auto one = [&](const DirectionCalibrationSummary& s, const QString& title) {
    h += ResultHtml::tr(
             "<p><b>%1</b>: camera rotation theta %2 deg (1 sigma %3), scale ratio %4, "
             "RMS %5 mm, worst length error %6 mm</p>")
             .arg(title, Num(s.camera_rotation_deg, 4), Num(s.sigma_rotation_deg, 4),
                  Num(s.scale_ratio, 5), Num(s.rms_mm, 4), Num(s.max_length_error_mm, 4));
  };
  if (auto s = Field<DirectionCalibrationSummary>(j, "summary")) {
    one(*s, ResultHtml::tr("All moves"));
    QString rows =
        Row({ResultHtml::tr("move"), ResultHtml::tr("hole"), ResultHtml::tr("residual x (mm)"),
             ResultHtml::tr("residual y (mm)"), ResultHtml::tr("length error (mm)")},
            true);
    for (const auto& r : s->residuals)
      rows += Row({QString::number(r.move_index), Esc(r.id), Num(r.residual_mm.x(), 4),
                   Num(r.residual_mm.y(), 4), Num(r.length_error_mm, 4)});
    h += Table(rows);
  }
  if (auto s = Field<DirectionCalibrationSummary>(j, "plate_only"))
    one(*s, ResultHtml::tr("Plate moves only (the paper's method)"));
  return h;
}

QString LaserHtml(const nlohmann::json& j) {
  auto s = codec::FromJson<LaserCalibrationSummary>(j, "laser calibration");
  if (!s) return {};
  QString h = ResultHtml::tr(
                  "<p><b>Beam angle</b> %1 deg (1 sigma %2); slope %3, intercept %4 mm, "
                  "RMS %5 mm</p>")
                  .arg(Num(s->beam_angle_deg, 4), Num(s->sigma_beam_angle_deg, 4), Num(s->slope, 5),
                       Num(s->intercept_mm, 4), Num(s->rms_mm, 4));
  QString rows = Row({ResultHtml::tr("gauge"), ResultHtml::tr("residual (mm)")}, true);
  for (std::size_t i = 0; i < s->residuals_mm.size(); ++i)
    rows += Row({QString::number(i + 1), Num(s->residuals_mm[i], 4)});
  return h + Table(rows);
}

QString ZeroHtml(const nlohmann::json& j) {
  auto s = codec::FromJson<LaserZeroSummary>(j, "laser zero");
  if (!s) return {};
  return ResultHtml::tr(
             "<p><b>Laser zero</b> s_z0 = %1 mm (1 sigma of the mean %2 mm, of one "
             "reading %3 mm) from %4 readings at the safety height %5 mm</p>")
      .arg(Num(s->s_z0_mm, 4), Num(s->sigma_mean_mm, 4), Num(s->sigma_mm, 4))
      .arg(s->count)
      .arg(Num(s->safety_height_mm, 2));
}

}  // namespace

QString VerdictBadgeHtml(Verdict v) {
  return QStringLiteral("<span style='background-color:%1; color:black'>&nbsp;%2&nbsp;</span>")
      .arg(VerdictBackground(v).name(), VerdictText(v).toUpper());
}

QString ResultHtml(const session::ResultRecord& r) {
  QString h = ResultHtml::tr("<h3>Result %1 &middot; %2 &middot; %3</h3>")
                  .arg(r.id)
                  .arg(Esc(r.method), VerdictBadgeHtml(r.verdict));
  h += ResultHtml::tr("<p>%1 by %2, drillcal %3")
           .arg(Esc(r.created_utc), Esc(r.created_by), Esc(r.software_version));
  if (r.derived_from) h += ResultHtml::tr("; re-solves result %1 (kept)").arg(*r.derived_from);
  h += QStringLiteral("</p>");
  if (!r.reasons.empty()) {
    h += QStringLiteral("<ul>");
    for (const auto& reason : r.reasons)
      h += QStringLiteral("<li>%1</li>").arg(Esc(i18n::CoreText(reason)));
    h += QStringLiteral("</ul>");
  }
  QString body;
  switch (r.step) {
    case session::Step::kBaseDetection: {
      auto s = codec::FromJson<BaseDetectionSummary>(r.summary, "base detection");
      body = s ? BaseHtml(*s)
               : ResultHtml::tr("<p>The stored summary cannot be decoded: %1</p>")
                     .arg(Esc(i18n::CoreText(s.error().message)));
      break;
    }
    case session::Step::kPositionCalibration:
      body = PositionHtml(r.summary);
      break;
    case session::Step::kDirectionCalibration:
      body = DirectionHtml(r.summary);
      break;
    case session::Step::kLaserCalibration:
      body = LaserHtml(r.summary);
      break;
    case session::Step::kLaserZeroing:
      body = ZeroHtml(r.summary);
      break;
    case session::Step::kExport:
      break;
  }
  if (body.isEmpty()) {
    body = QStringLiteral("<pre>%1</pre>").arg(Esc(r.summary.dump(2)));
  }
  return h + body;
}

}  // namespace drillcal::ui::review
