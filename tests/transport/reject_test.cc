// Invalid messages: the Writer refuses to send them; samples written with a
// raw Fast DDS writer of the IDL type (bypassing every check) are dropped
// and counted by the Reader, which still hands out the valid ones after.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "convert.h"
#include "endpoint.h"
#include "flatslide/idl/flatslidePubSubTypes.h"
#include "test_util.h"

namespace flatslide::transport::test {
namespace {

// A raw writer of topic "<prefix>/<topic>" with the profile of `kind`.
template <class Support>
std::unique_ptr<detail::WriterCore> raw_writer(const std::string& kind, const std::string& topic = "") {
  const TransportConfig c = test_config();
  auto participant = std::make_shared<detail::Participant>(c, "raw");
  return std::make_unique<detail::WriterCore>(participant, c.topic_prefix + "/" + (topic.empty() ? kind : topic), new Support(),
                                              kind + "_writer");
}

class Reject : public ::testing::Test {
 protected:
  Reject() : node_(test_config(), "reader") {}
  Node node_;
  std::mt19937_64 rng_{7};
};

// Sends `bad` raw and waits for its rejection (a KEEP_LAST(1) reader could
// otherwise replace it by the next), then `good`; the reader yields only
// `good`.
template <class R, class Idl, class T>
void expect_dropped(detail::WriterCore& raw, R& reader, Idl bad, const T& good, const std::string& why) {
  ASSERT_TRUE(matched(raw, reader));
  const uint64_t before = reader.rejected();
  ASSERT_EQ(raw.write(&bad), "");
  T got;
  ASSERT_TRUE(eventually([&] { return !reader.take(got) && reader.rejected() == before + 1; }));
  EXPECT_NE(reader.last_rejection().find(why), std::string::npos) << reader.last_rejection();
  Idl ok;
  to_idl(good, ok);
  ASSERT_EQ(raw.write(&ok), "");
  ASSERT_TRUE(receive(reader, got));
  EXPECT_TRUE(same(good, got));
  EXPECT_EQ(reader.rejected(), before + 1);
}

TEST_F(Reject, WrongProtocolVersion) {
  auto raw = raw_writer<msg::WeightsPacketPubSubType>("weights");
  auto reader = node_.weights_reader();
  const protocol::WeightsPacket good = random_weights(rng_, 1000, 2);
  msg::WeightsPacket bad;
  to_idl(good, bad);
  bad.protocol_version(protocol::kProtocolVersion + 1);
  expect_dropped(*raw, reader, bad, good,
                 "protocol_version " + std::to_string(protocol::kProtocolVersion + 1));
}

TEST_F(Reject, BadWeightsChecksum) {
  auto raw = raw_writer<msg::WeightsPacketPubSubType>("weights");
  auto reader = node_.weights_reader();
  const protocol::WeightsPacket good = random_weights(rng_, 1000, 3);
  msg::WeightsPacket bad;
  to_idl(good, bad);
  bad.checksum(good.checksum + 1);
  expect_dropped(*raw, reader, bad, good, "checksum");
}

TEST_F(Reject, NanReward) {
  auto raw = raw_writer<msg::TransitionBatchPubSubType>("transitions");
  auto reader = node_.transitions_reader();
  const protocol::TransitionBatch good = random_batch(rng_, 4, 3);
  msg::TransitionBatch bad;
  to_idl(good, bad);
  bad.transitions()[2].reward_total(std::numeric_limits<double>::quiet_NaN());
  expect_dropped(*raw, reader, bad, good, "transitions[2]: reward.total");
}

TEST_F(Reject, OversizeAndZeroBatch) {
  auto raw = raw_writer<msg::SampleRequestPubSubType>("sample_request");
  auto reader = node_.sample_request_reader();
  msg::SampleRequest zero, huge;
  to_idl(protocol::SampleRequest{1, 1, 0}, zero);
  to_idl(protocol::SampleRequest{1, 2, 1000000}, huge);
  expect_dropped(*raw, reader, zero, protocol::SampleRequest{1, 3, 256}, "batch_size 0");
  expect_dropped(*raw, reader, huge, protocol::SampleRequest{1, 4, 256}, "batch_size 1000000");
  EXPECT_EQ(reader.rejected(), 2u);
}

TEST_F(Reject, UnknownEnumFailsConversion) {
  auto raw = raw_writer<msg::SampleReplyPubSubType>("sample_reply", "sample_reply/5");
  auto reader = node_.sample_reply_reader(5);
  const protocol::SampleReply good = random_reply(rng_, 5, 2, 2);
  msg::SampleReply bad;
  to_idl(good, bad);
  bad.status(9);
  expect_dropped(*raw, reader, bad, good, "conversion failed: status 9");
}

// A type support whose first sample leaves with a bad encapsulation byte
// (fastcdr throws on it): what a buggy or hostile participant can send.
struct FirstSampleUndecodable : msg::WeightsPacketPubSubType {
  bool corrupted = false;
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    if (!msg::WeightsPacketPubSubType::serialize(data, payload)) return false;
    if (!corrupted) payload->data[0] = 0x08;
    corrupted = true;
    return true;
  }
};

// Before GuardedSupport (topics.h) this sample's exception ended the
// receiving process; now it is dropped and counted like any invalid one.
TEST_F(Reject, UndecodablePayloadIsDroppedNotFatal) {
  auto raw = raw_writer<FirstSampleUndecodable>("weights");
  auto reader = node_.weights_reader();
  const protocol::WeightsPacket good = random_weights(rng_, 1000, 4);
  msg::WeightsPacket bad;
  to_idl(good, bad);
  expect_dropped(*raw, reader, bad, good, "undecodable");
}

TEST_F(Reject, WriterRefusesInvalidMessages) {
  auto w = node_.weights_writer();
  protocol::WeightsPacket m = random_weights(rng_, 100, 1);
  m.checksum ^= 1;
  EXPECT_FALSE(w.write(m));
  EXPECT_NE(w.last_error().find("checksum"), std::string::npos) << w.last_error();
  auto t = node_.transitions_writer();
  protocol::TransitionBatch b = random_batch(rng_, 2, 2);
  b.transitions[1].discount = std::nan("");
  EXPECT_FALSE(t.write(b));
  EXPECT_NE(t.last_error().find("transitions[1]: discount"), std::string::npos) << t.last_error();
  EXPECT_FALSE(Writer<protocol::Command>().write(protocol::Command{}));
}

}  // namespace
}  // namespace flatslide::transport::test
