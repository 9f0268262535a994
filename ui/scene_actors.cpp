#include "ui/scene_actors.h"

#include <QCoreApplication>
#include <QString>
#include <QtGlobal>
#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyLine.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace drillcal::ui {
namespace {

void SetColour(vtkProperty* p, const std::array<double, 3>& rgb) {
  p->SetColor(rgb[0], rgb[1], rgb[2]);
}

// Matte material: under the camera headlight a surface facing the viewer shows exactly `rgb`.
void Matte(vtkProperty* p, const std::array<double, 3>& rgb) {
  SetColour(p, rgb);
  p->SetAmbient(0.35);
  p->SetDiffuse(0.65);
  p->SetSpecular(0.0);
}

vtkSmartPointer<vtkMatrix4x4> ToVtk(const Eigen::Matrix4d& m) {
  auto out = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out->SetElement(r, c, m(r, c));
  return out;
}

const Hole* FindHole(const HoleList& holes, const std::string& id) {
  for (const Hole& h : holes)
    if (h.id == id) return &h;
  return nullptr;
}

}  // namespace

SceneActors::SceneActors(vtkRenderer* renderer) : renderer_(renderer) {
  renderer_->SetBackground(SceneColours::kBackground[0], SceneColours::kBackground[1],
                           SceneColours::kBackground[2]);
}

SceneActors::~SceneActors() {
  for (auto& p : props_) renderer_->RemoveViewProp(p);
}

void SceneActors::AddLoop(const std::vector<Eigen::Vector3d>& points,
                          const std::array<double, 3>& rgb, double width) {
  if (points.size() < 2) return;
  auto pts = vtkSmartPointer<vtkPoints>::New();
  for (const Eigen::Vector3d& p : points) pts->InsertNextPoint(p.x(), p.y(), p.z());
  auto line = vtkSmartPointer<vtkPolyLine>::New();
  const vtkIdType n = static_cast<vtkIdType>(points.size());
  line->GetPointIds()->SetNumberOfIds(n + 1);
  for (vtkIdType i = 0; i < n; ++i) line->GetPointIds()->SetId(i, i);
  line->GetPointIds()->SetId(n, 0);  // closed
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->InsertNextCell(line);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetLines(cells);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  Matte(actor->GetProperty(), rgb);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width * dpr_));
  renderer_->AddActor(actor);
  props_.push_back(actor);
}

void SceneActors::AddSphere(const Eigen::Vector3d& p, double radius,
                            const std::array<double, 3>& rgb, bool wireframe) {
  auto src = vtkSmartPointer<vtkSphereSource>::New();
  src->SetCenter(p.x(), p.y(), p.z());
  src->SetRadius(radius);
  src->SetThetaResolution(wireframe ? 10 : 32);
  src->SetPhiResolution(wireframe ? 6 : 24);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(src->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  Matte(actor->GetProperty(), rgb);
  if (wireframe) {
    actor->GetProperty()->SetRepresentationToWireframe();
    actor->GetProperty()->SetAmbient(1.0);
    actor->GetProperty()->SetDiffuse(0.0);
    actor->GetProperty()->SetLineWidth(1.0);
  }
  renderer_->AddActor(actor);
  props_.push_back(actor);
}

void SceneActors::AddArrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double width,
                           const std::array<double, 3>& rgb, double opacity) {
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  if (!(length > 1e-9)) return;
  // vtkArrowSource points along +X over [0, 1]; scale it to `length` x `width` and rotate +X onto
  // d.
  const Eigen::Vector3d x = d / length;
  Eigen::Vector3d helper =
      std::abs(x.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = helper.cross(x).normalized();
  const Eigen::Vector3d z = x.cross(y);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  const double shaft_scale = width / 0.1;  // the source's tip radius is 0.1
  m.block<3, 1>(0, 0) = x * length;
  m.block<3, 1>(0, 1) = y * shaft_scale;
  m.block<3, 1>(0, 2) = z * shaft_scale;
  m.block<3, 1>(0, 3) = from;
  auto src = vtkSmartPointer<vtkArrowSource>::New();
  src->SetTipResolution(24);
  src->SetShaftResolution(16);
  // Keep the tip about two widths long whatever the arrow's length.
  const double tip = std::clamp(2.5 * width / length, 0.05, 0.5);
  src->SetTipLength(tip);
  src->SetTipRadius(0.1);
  src->SetShaftRadius(0.04);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(src->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetUserMatrix(ToVtk(m));
  Matte(actor->GetProperty(), rgb);
  actor->GetProperty()->SetOpacity(opacity);
  renderer_->AddActor(actor);
  props_.push_back(actor);
}

void SceneActors::AddLabel(const Eigen::Vector3d& p, const QString& text, int font_px,
                           const std::array<double, 3>& rgb, int offset_x, int offset_y) {
  auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  label->SetInput(text.toUtf8().constData());
  label->SetPosition(p.x(), p.y(), p.z());
  label->SetDisplayOffset(qRound(offset_x * dpr_), qRound(offset_y * dpr_));
  vtkTextProperty* tp = label->GetTextProperty();
  tp->SetFontSize(font_px);
  tp->SetColor(rgb[0], rgb[1], rgb[2]);
  tp->SetBold(true);
  tp->SetShadow(true);
  tp->SetJustificationToCentered();
  tp->SetVerticalJustificationToBottom();
  renderer_->AddActor(label);
  props_.push_back(label);
}

void SceneActors::AddFrame(const Rigid3& base_from_frame, double length, double width,
                           double opacity, const QString& name, int label_offset_px,
                           int label_offset_x_px) {
  const Eigen::Vector3d o = base_from_frame.translation();
  const Eigen::Matrix3d r = base_from_frame.linear();
  const std::array<std::array<double, 3>, 3> colours{SceneColours::kAxisX, SceneColours::kAxisY,
                                                     SceneColours::kAxisZ};
  const char* letters[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d tip = o + r.col(i) * length;
    AddArrow(o, tip, width, colours[i], opacity);
    AddLabel(tip, QString::fromLatin1(letters[i]), 13, colours[i], 0, 4);
  }
  if (!name.isEmpty())
    AddLabel(o, name, 15, SceneColours::kText, label_offset_x_px, label_offset_px);
}

void SceneActors::Build(const SceneContent& content, double magnification,
                        double device_pixel_ratio) {
  dpr_ = device_pixel_ratio > 0 ? device_pixel_ratio : 1.0;
  for (auto& p : props_) renderer_->RemoveViewProp(p);
  props_.clear();

  // Sizes follow the spread of the holes so that any cell size looks the same.
  Eigen::AlignedBox3d box;
  for (const Hole& h : content.nominal) box.extend(h.p_mm);
  for (const Hole& h : content.measured) box.extend(h.p_mm);
  if (content.base_from_workpiece_nominal)
    box.extend(content.base_from_workpiece_nominal->translation());
  double spread = box.isEmpty() ? 0.0 : box.diagonal().norm();
  if (!(spread > 10.0)) spread = 100.0;
  const double r = 0.03 * spread;
  const double centre_distance = box.isEmpty() ? 0.0 : box.center().norm();

  AddFrame(Rigid3::Identity(), std::max(0.25 * spread, 0.08 * centre_distance),
           std::max(0.25 * r, 0.004 * centre_distance), 1.0,
           QCoreApplication::translate("SceneActors", "ROBOT BASE"), -28, -40);

  for (const Hole& h : content.nominal) {
    AddSphere(h.p_mm, 1.5 * r, SceneColours::kNominal, true);
    AddLabel(h.p_mm, QString::fromStdString(h.id), 16, SceneColours::kText, 22, 12);
  }
  // Holes excluded from the fit are drawn as excluded (their own colour, "excluded" by the id),
  // not as fit or check holes.
  std::set<std::string> excluded;
  if (content.detection)
    for (const HoleResidual& e : content.detection->excluded_residuals) excluded.insert(e.id);
  for (const Hole& h : content.measured) {
    const bool out = excluded.count(h.id) > 0;
    AddSphere(h.p_mm, r,
              out                        ? SceneColours::kExcluded
              : h.role == HoleRole::kFit ? SceneColours::kMeasuredFit
                                         : SceneColours::kMeasuredCheck,
              false);
    if (out)
      AddLabel(h.p_mm, QCoreApplication::translate("SceneActors", "excluded"), 14,
               SceneColours::kExcludedText, 52, -12);
    else if (FindHole(content.nominal, h.id) == nullptr)
      AddLabel(h.p_mm, QString::fromStdString(h.id), 16, SceneColours::kText, 22, 12);
  }

  // Compensation zones: each outline in its colour, the zone measured last drawn thicker, its name
  // and base at the outline's centre.
  for (std::size_t k = 0; k < content.zones.size(); ++k) {
    const SceneContent::Zone& z = content.zones[k];
    if (z.outline.empty()) continue;
    const auto& colour = SceneColours::kZones[k % SceneColours::kZones.size()];
    AddLoop(z.outline, colour, z.current ? 3.0 : 1.5);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : z.outline) centre += p;
    centre /= static_cast<double>(z.outline.size());
    AddLabel(centre,
             QCoreApplication::translate("SceneActors", "zone %1 · base %2")
                 .arg(z.name)
                 .arg(z.base_index),
             15, colour, -40, 0);
  }

  // The corrected base is usually millimetres from the nominal one: one label for both then
  // (two labels at one spot overlap).
  bool bases_together = false;
  if (content.base_from_workpiece_nominal && content.detection) {
    const Eigen::Vector3d nominal = content.base_from_workpiece_nominal->translation();
    const Eigen::Vector3d corrected =
        (content.detection->actual_from_nominal * *content.base_from_workpiece_nominal)
            .translation();
    bases_together = (corrected - nominal).norm() < 0.05 * spread;
  }
  if (content.base_from_workpiece_nominal) {
    AddFrame(*content.base_from_workpiece_nominal, 0.35 * spread, 0.22 * r, 0.45,
             bases_together ? QCoreApplication::translate("SceneActors", "BASE nominal / corrected")
                            : QCoreApplication::translate("SceneActors", "BASE nominal"),
             -38, 60);
  }
  if (content.detection) {
    const BaseDetectionSummary& s = *content.detection;
    const Rigid3& c = s.actual_from_nominal;
    auto draw = [&](const std::vector<HoleResidual>& list, const std::array<double, 3>& colour) {
      for (const HoleResidual& res : list) {
        const Hole* n = FindHole(content.nominal, res.id);
        if (n == nullptr || !res.d_mm.allFinite()) continue;
        const Eigen::Vector3d from = c * n->p_mm;
        AddArrow(from, from + magnification * res.d_mm, 0.45 * r, colour, 1.0);
      }
    };
    draw(s.residuals, SceneColours::kResidual);
    draw(s.check_residuals, SceneColours::kResidual);
    draw(s.excluded_residuals, SceneColours::kExcluded);
    if (content.base_from_workpiece_nominal) {
      AddFrame(
          c * *content.base_from_workpiece_nominal, 0.35 * spread, 0.3 * r, 1.0,
          bases_together ? QString() : QCoreApplication::translate("SceneActors", "BASE corrected"),
          -60, 60);
    }
    // The magnification and the fit RMS are in the toolbar and the method panels: no caption
    // over the scene (in small views it ran over the labels).
  }
}

void SceneActors::ResetCamera() {
  vtkCamera* cam = renderer_->GetActiveCamera();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(1.0, -1.4, 0.9);
  cam->SetViewUp(0, 0, 1);
  renderer_->ResetCamera();
  cam->Zoom(1.3);  // ResetCamera fits the bounding sphere, which leaves wide margins
  renderer_->ResetCameraClippingRange();
}

}  // namespace drillcal::ui
