// Node: the participant and the factory of each topic's endpoints. Topic
// "<prefix>/<kind>" uses the XML profiles "<kind>_writer" / "<kind>_reader".
#include <string>

#include "endpoint.h"
#include "flatslide/transport.h"
#include "topics.h"

namespace flatslide::transport {

Node::Node(const TransportConfig& config, const std::string& name)
    : participant_(std::make_shared<detail::Participant>(config, name)), name_(name), prefix_(config.topic_prefix) {}
Node::~Node() = default;
Node::Node(Node&&) noexcept = default;
Node& Node::operator=(Node&&) noexcept = default;

template <class T>
Writer<T> Node::writer(const std::string& kind, const std::string& topic) {
  return Writer<T>(std::make_unique<detail::WriterCore>(
      participant_, prefix_ + "/" + topic, new typename detail::Idl<T>::support(), kind + "_writer"));
}

template <class T>
Reader<T> Node::reader(const std::string& kind, const std::string& topic) {
  return Reader<T>(std::make_unique<detail::ReaderCore>(
      participant_, prefix_ + "/" + topic, new typename detail::Idl<T>::support(), kind + "_reader"));
}

using namespace protocol;  // NOLINT: the message names below

#define FLATSLIDE_TOPIC(T, kind)                                         \
  Writer<T> Node::kind##_writer() { return writer<T>(#kind, #kind); }   \
  Reader<T> Node::kind##_reader() { return reader<T>(#kind, #kind); }
FLATSLIDE_TOPIC(TransitionBatch, transitions)
FLATSLIDE_TOPIC(EpisodeResult, episodes)
FLATSLIDE_TOPIC(WeightsPacket, weights)
FLATSLIDE_TOPIC(CurriculumBroadcast, curriculum)
FLATSLIDE_TOPIC(SampleRequest, sample_request)
FLATSLIDE_TOPIC(Command, command)
FLATSLIDE_TOPIC(StatusReport, status)
FLATSLIDE_TOPIC(EvalReport, eval)
#undef FLATSLIDE_TOPIC

Writer<SampleReply> Node::sample_reply_writer(uint32_t learner_id) {
  return writer<SampleReply>("sample_reply", "sample_reply/" + std::to_string(learner_id));
}

Reader<SampleReply> Node::sample_reply_reader(uint32_t learner_id) {
  return reader<SampleReply>("sample_reply", "sample_reply/" + std::to_string(learner_id));
}

}  // namespace flatslide::transport
