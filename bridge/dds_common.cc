#include "bridge/dds_common.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

#include "bridge/dds_bridge.h"
#include "shipsim_msgs.h"

namespace shipsim::bridge::detail {

std::string DdsError(const std::string& what, dds_return_t rc) {
  return what + ": " + dds_strretcode(rc) + " (" + std::to_string(rc) + ")";
}

std::expected<std::string, std::string> ReadConfigXml(const DdsConfig& cfg) {
  if (cfg.config_file.empty())
    return std::unexpected(std::string("DDS config_file is empty: pass the Cyclone DDS XML file (e.g. "
                                       "config/dds/loopback.xml)"));
  std::ifstream in(cfg.config_file);
  if (!in) return std::unexpected("cannot read the DDS config file '" + cfg.config_file + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();  // passed as is: Cyclone 0.10.2 accepts the <?xml ...?> declaration inline
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos)
    return std::unexpected("the DDS config file '" + cfg.config_file + "' is empty");
  return xml;
}

std::expected<DomainParticipant, std::string> JoinDomain(const DdsConfig& cfg) {
  auto xml = ReadConfigXml(cfg);
  if (!xml) return std::unexpected(xml.error());
  if (cfg.domain_id >= 230) return std::unexpected("DDS domain id " + std::to_string(cfg.domain_id) + " above 229");
  const auto id = static_cast<dds_domainid_t>(cfg.domain_id);
  DomainParticipant dp;
  const dds_entity_t d = dds_create_domain(id, xml->c_str());
  if (d > 0) {
    dp.domain = d;
  } else if (d != DDS_RETCODE_PRECONDITION_NOT_MET) {  // NOT_MET: this process has the domain already
    return std::unexpected(DdsError("dds_create_domain(" + std::to_string(id) + ", " + cfg.config_file + ")", d));
  }
  dp.participant = dds_create_participant(id, nullptr, nullptr);
  if (dp.participant < 0) {
    const std::string e = DdsError("dds_create_participant(" + std::to_string(id) + ")", dp.participant);
    if (dp.domain > 0) dds_delete(dp.domain);
    return std::unexpected(e);
  }
  return dp;
}

void LeaveDomain(DomainParticipant* dp) {
  if (dp->participant > 0) dds_delete(dp->participant);  // may be gone already with the owner's domain: harmless
  if (dp->domain > 0) dds_delete(dp->domain);
  *dp = {};
}

const dds_topic_descriptor_t* Descriptor(TopicKind k) {
  switch (k) {
    case TopicKind::kShipState: return &shipsim_msgs_msg_dds__ShipState__desc;
    case TopicKind::kShipInfo: return &shipsim_msgs_msg_dds__ShipInfo__desc;
    case TopicKind::kSimStatus: return &shipsim_msgs_msg_dds__SimStatus__desc;
    case TopicKind::kWaveField: return &shipsim_msgs_msg_dds__WaveField__desc;
    case TopicKind::kInstructorCommand: return &shipsim_msgs_msg_dds__InstructorCommand__desc;
  }
  return nullptr;
}

const char* DdsTopicName(TopicKind k) {
  switch (k) {
    case TopicKind::kShipState: return kTopicShipState;
    case TopicKind::kShipInfo: return kTopicShipInfo;
    case TopicKind::kSimStatus: return kTopicSimStatus;
    case TopicKind::kWaveField: return kTopicWaveField;
    case TopicKind::kInstructorCommand: return kTopicInstructorCommand;
  }
  return "";
}

dds_qos_t* WriterQos(TopicKind k, double state_rate_hz) {
  dds_qos_t* q = dds_create_qos();
  switch (k) {
    case TopicKind::kShipState: {
      // a stream of latest values: a lost sample is superseded 1/rate later, retransmitting it is pointless
      dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      const double period_s = 1.0 / std::max(state_rate_hz, 1e-3);
      dds_qset_deadline(q, static_cast<dds_duration_t>(3 * period_s * 1e9));
      // automatic: asserted by the participant (Cyclone's PMD messages), not by our writes; the lease bounds how
      // long a reader takes to notice a vanished simulator. At least 1 s, to keep the liveliness traffic low.
      dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, static_cast<dds_duration_t>(std::max(3 * period_s, 1.0) * 1e9));
      break;
    }
    case TopicKind::kShipInfo:
      // static: reliable and kept for late joiners
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case TopicKind::kSimStatus:
      // low rate, carries the rejections: reliable; only the latest matters
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(10));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      break;
    case TopicKind::kWaveField:
      // large and superseded: best effort
      dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      break;
    case TopicKind::kInstructorCommand:
      // the client's writer: every command must arrive, in order
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 16);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      break;
  }
  return q;
}

dds_qos_t* ReaderQos(TopicKind k) {
  dds_qos_t* q = dds_create_qos();
  switch (k) {
    case TopicKind::kShipState:
      // no requested deadline: the offered one depends on the bridge's rate; a shorter request would not match
      dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 32);  // depth is not matched: room between two polls
      break;
    case TopicKind::kShipInfo:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case TopicKind::kSimStatus:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 8);
      break;
    case TopicKind::kWaveField:
      dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 2);
      break;
    case TopicKind::kInstructorCommand:
      // the bridge's reader: reliable, volatile (a command is for now, not for a simulator started later)
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 16);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      break;
  }
  return q;
}

dds_qos_t* ShipIdWatchQos() {
  dds_qos_t* q = ReaderQos(TopicKind::kShipInfo);
  // keep last is per instance, and every writer of our id writes the one instance of our key: ours and up to 15
  // others' samples between two takes (ShipInfo is written once per writer)
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 16);
  return q;
}

double WallUtcS() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace shipsim::bridge::detail
