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
  WriteWavePatternFields(stem, body, r.free_surface, r.fs_elevation, r.fs_incident_elevation, r.end_time_s,
                         "shipsim panel drift", label, say);
}

void WriteWavePatternFields(const std::string& stem, const PanelMeshResult& body, const panel::Mesh& fs,
                            const Eigen::VectorXd& elevation, const Eigen::VectorXd& incident, double t_s,
                            const std::string& source, const std::string& label,
                            const std::function<void(const std::string&)>& say) {
  if (fs.size() == 0 || elevation.size() != fs.size() || incident.size() != fs.size()) {
    say("warning: no wave pattern: the run kept no free-surface state");
    return;
  }
  const Eigen::VectorXd total = elevation + incident;
  std::vector<VtkField> ff = GeometryFields(fs);
  ff.push_back({"elevation_m", ToStd(elevation), 1});
  ff.push_back({"incident_elevation_m", ToStd(incident), 1});
  ff.push_back({"total_elevation_m", ToStd(total), 1});
  std::vector<VtkPart> parts = {{&body.body, GeometryFields(body.body)}, {&fs, ff}};
  if (auto w = WriteVtk(stem + "_waves.vtp", parts, VtkFormat::kXml,
                        fmt::format("{}, {}, t = {:.3f} s", source, label, t_s));
      !w)
    say("warning: " + w.error());
  for (const bool with_incident : {false, true}) {
    RenderLayer lb, lf;
    lb.mesh = &body.body;
    lf.mesh = &fs;
    lf.edges = false;
    lf.scalar = ToStd(with_incident ? total : elevation);
    RenderOptions ro;
    ro.title = fmt::format("{}: {}", body.name,
                           with_incident ? "the total wave elevation (incident + the body's)"
                                         : "the waves the body makes (radiated + diffracted)");
    ro.subtitle = fmt::format("{}; t = {:.2f} s, {} + {} panels; per metre of incident amplitude; seen from "
                              "above, bow to the right", label, t_s, body.body.size(), fs.size());
    ro.scalar_label = "elevation [m/m]";
    ro.azimuth_deg = -90;
    ro.elevation_deg = 90;
    ro.axes = false;
    if (auto w = RenderPng(stem + (with_incident ? "_waves_total.png" : "_waves.png"), {lf, lb}, ro); !w)
      say("warning: " + w.error());
  }
}

}  // namespace shipsim::tools
