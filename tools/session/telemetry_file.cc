#include "tools/session/telemetry_file.h"

#include "tools/output/json_file.h"
#include "tools/session/run_session.h"

namespace shipsim::tools {

TelemetryFile::TelemetryFile(std::string path, Compose compose)
    : path_(std::move(path)), compose_(std::move(compose)), last_(std::chrono::steady_clock::now()) {}

void TelemetryFile::Update(Loop& loop, std::chrono::steady_clock::time_point now) {
  if (path_.empty() || now - last_ <= std::chrono::seconds(1)) return;
  loop.telemetry_out().Update();
  WriteJsonFileAtomically(path_, compose_(loop.telemetry_out().front()));
  last_ = now;
}

void TelemetryFile::Final(const LoopTelemetry& t, const TickRecord& final_record, bool stopped_by_signal) {
  if (path_.empty()) return;
  nlohmann::json j = compose_(t);
  j["final_state"] = FinalStateJson(final_record);
  j["stopped_by_signal"] = stopped_by_signal;
  WriteJsonFileAtomically(path_, j);
}

}  // namespace shipsim::tools
