#include "tools/commands/panel_wave_pattern.h"

#include <vector>

#include <fmt/format.h>

#include "tools/output/png_render.h"
#include "tools/output/vtk_writer.h"

namespace shipsim::tools {
namespace {
std::vector<double> ToStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
}  // namespace

void WriteWavePattern(const std::string& stem, const PanelMeshResult& body, const panel::WaveResponseResult& r,
                      const std::string& label, const std::function<void(const std::string&)>& say) {
  const panel::Mesh& fs = r.free_surface;
  if (fs.size() == 0 || r.fs_elevation.size() != fs.size() || r.fs_incident_elevation.size() != fs.size()) {
    say("warning: no wave pattern: the run kept no free-surface state");
    return;
  }
  const Eigen::VectorXd total = r.fs_elevation + r.fs_incident_elevation;
  std::vector<VtkField> ff = GeometryFields(fs);
  ff.push_back({"elevation_m", ToStd(r.fs_elevation), 1});
  ff.push_back({"incident_elevation_m", ToStd(r.fs_incident_elevation), 1});
  ff.push_back({"total_elevation_m", ToStd(total), 1});
  std::vector<VtkPart> parts = {{&body.body, GeometryFields(body.body)}, {&fs, ff}};
  if (auto w = WriteVtk(stem + "_waves.vtp", parts, VtkFormat::kXml,
                        fmt::format("shipsim panel drift, {}, t = {:.3f} s", label, r.end_time_s));
      !w)
    say("warning: " + w.error());
  for (const bool with_incident : {false, true}) {
    RenderLayer lb, lf;
    lb.mesh = &body.body;
    lf.mesh = &fs;
    lf.edges = false;
    lf.scalar = ToStd(with_incident ? total : r.fs_elevation);
    RenderOptions ro;
    ro.title = fmt::format("{}: {}, {}", body.name,
                           with_incident ? "the total wave elevation (incident + the body's)"
                                         : "the waves the body makes (radiated + diffracted)",
                           label);
    ro.subtitle = fmt::format("t = {:.2f} s, {} + {} panels; per metre of incident amplitude; seen from above, "
                              "bow to the right", r.end_time_s, r.n_body, r.n_fs);
    ro.scalar_label = "elevation [m/m]";
    ro.azimuth_deg = -90;
    ro.elevation_deg = 90;
    ro.axes = false;
    if (auto w = RenderPng(stem + (with_incident ? "_waves_total.png" : "_waves.png"), {lf, lb}, ro); !w)
      say("warning: " + w.error());
  }
}

}  // namespace shipsim::tools
