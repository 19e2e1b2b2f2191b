// Internals shared by the bridge and the client (not installed, not for other modules): joining a domain with the
// XML configuration, the QoS of each topic (one place, so that both sides always match), error texts.
#pragma once

#include <dds/dds.h>

#include <expected>
#include <string>

#include "bridge/dds_config.h"

namespace shipsim::bridge::detail {

// "dds_create_writer(ShipState): Bad Parameter (-3)"
std::string DdsError(const std::string& what, dds_return_t rc);

// The contents of cfg.config_file (an empty name is an error: the caller decides the default).
std::expected<std::string, std::string> ReadConfigXml(const DdsConfig& cfg);

// A participant in cfg.domain_id configured with the XML. The domain is created with dds_create_domain(); if this
// process has it already (a bridge and a client in one process, as in tests) the participant joins the existing
// one and `domain` stays 0 (not ours to delete; its configuration is the first creator's).
struct DomainParticipant {
  dds_entity_t domain = 0;
  dds_entity_t participant = 0;
};
std::expected<DomainParticipant, std::string> JoinDomain(const DdsConfig& cfg);
void LeaveDomain(DomainParticipant* dp);  // deletes the participant, and the domain if we created it

enum class TopicKind { kShipState, kShipInfo, kSimStatus, kWaveField, kInstructorCommand };
const dds_topic_descriptor_t* Descriptor(TopicKind k);
const char* DdsTopicName(TopicKind k);

// Writer QoS of the bridge (state_rate_hz sets the ShipState deadline) and reader QoS that match them. The caller
// owns the result (dds_delete_qos).
dds_qos_t* WriterQos(TopicKind k, double state_rate_hz);
dds_qos_t* ReaderQos(TopicKind k);
// The bridge's own ShipInfo reader, which looks for another simulator publishing our ship id: ShipInfo's reader QoS
// (reliable, transient local: it gets the ShipInfo of a simulator started earlier too) with a deeper history, so
// that two writers' samples of one key between two takes are both seen.
dds_qos_t* ShipIdWatchQos();

double WallUtcS();

}  // namespace shipsim::bridge::detail
