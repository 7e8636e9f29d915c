// The conversion between Transition and its IDL form, without DDS: every
// field survives to_idl + from_idl, and from_idl names what does not fit.
#include <gtest/gtest.h>

#include <string>

#include "../replay/replay_test_util.h"
#include "convert.h"

namespace flatslide::transport {
namespace {

Transition round_trip(const Transition& in) {
  msg::Transition wire;
  to_idl(in, wire);
  Transition out;
  EXPECT_EQ(from_idl(wire, out), "");
  return out;
}

TEST(ConvertTransition, EveryFieldRoundTrips) {
  const Transition full = flatslide::testing::every_field_transition();
  const Transition terminal = flatslide::testing::with_terminal(full);
  EXPECT_EQ(round_trip(full), full);
  EXPECT_EQ(round_trip(terminal), terminal);
  // Fields the conversion dropped before.
  const Transition got = round_trip(full);
  EXPECT_TRUE(got.action.is_press);
  EXPECT_EQ(got.action.press.point.x, 0.031);
  EXPECT_EQ(got.action.press.angle, -2.14);
}

TEST(ConvertTransition, IdlMembersHoldTheFields) {
  const Transition full = flatslide::testing::every_field_transition();
  msg::Transition wire;
  to_idl(full, wire);
  EXPECT_TRUE(wire.action_is_press());
  EXPECT_EQ(wire.action_press_y(), -0.027);
  EXPECT_EQ(wire.action_press_distance(), 0.077);
  EXPECT_EQ(wire.reward_fall(), -0.5);
  EXPECT_EQ(wire.reward_shaping(), 0.125);
  EXPECT_EQ(wire.flags(), msg::TRANSITION_TRUNCATED | msg::TRANSITION_FROM_DEMO_STATE);
  EXPECT_EQ(wire.state().table_graspable(), 0b0101);
  EXPECT_EQ(wire.state().objects()[0].flags(), msg::OBJECT_FELL | msg::OBJECT_TARGET);
  EXPECT_EQ(wire.state().objects()[0].shape_kind(), static_cast<uint8_t>(ShapeKind::kTrapezoid));
}

std::string from_idl_error(void (*spoil)(msg::Transition&)) {
  msg::Transition wire;
  to_idl(flatslide::testing::every_field_transition(), wire);
  spoil(wire);
  Transition out;
  return from_idl(wire, out);
}

TEST(ConvertTransition, FromIdlNamesWhatDoesNotFit) {
  EXPECT_EQ(from_idl_error([](msg::Transition& w) { w.flags(8); }), "unknown transition flags");
  EXPECT_EQ(from_idl_error([](msg::Transition& w) { w.next().objects()[1].flags(4); }),
            "next.objects[1]: unknown object flags");
  EXPECT_EQ(from_idl_error([](msg::Transition& w) { w.state().objects()[0].shape_kind(7); }),
            "state.objects[0]: shape kind 7 is no shape");
  EXPECT_EQ(from_idl_error([](msg::Transition& w) { w.state().table_graspable(16); }),
            "state.table_graspable has bits beyond the 4 edges");
}

}  // namespace
}  // namespace flatslide::transport
