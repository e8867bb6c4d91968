// AOVs through named slots (look/aov_slots.h): a look's slot for a name it
// did not declare is a failed check, not a silent offset; a request stores
// exactly the slots asked for, each channel's components consecutive.
#include "look/aov_slots.h"

#include "core/check.h"
#include "look/look.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

const AovLayout& layout() {
  static const AovLayout layout({{"k", AovChannel::Kind::Scalar},
                                 {"dir", AovChannel::Kind::Vector},
                                 {"tint", AovChannel::Kind::Color},
                                 {"st", AovChannel::Kind::UV}});
  return layout;
}

TEST(AovSlots, ASlotIsFoundByItsDeclaredName) {
  const AovSlot dir = layout().slot("dir"), st = layout().slot("st");
  EXPECT_EQ(dir.index, 1);
  EXPECT_EQ(dir.components, 3);
  EXPECT_EQ(st.index, 3);
  EXPECT_EQ(st.components, 2);
}

TEST(AovSlots, AnUndeclaredNameIsAFailedCheckNamingItAndTheDeclaredOnes) {
  try {
    layout().slot("dri");
    FAIL() << "no check failed";
  } catch (const InvariantViolation& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'dri'"), std::string::npos) << message;
    EXPECT_NE(message.find("k, dir, tint, st"), std::string::npos) << message;
  }
}

TEST(AovSlots, ARequestStoresOnlyTheSlotsAskedInTheOrderAsked) {
  AovRequest request(layout());
  EXPECT_EQ(request.size(), 0);
  EXPECT_EQ(request.ask(layout().slot("tint")), 0);
  EXPECT_EQ(request.ask(layout().slot("k")), 3);
  EXPECT_EQ(request.ask(layout().slot("tint")), 0);  // asked again: the same floats
  EXPECT_EQ(request.size(), 4);
  EXPECT_EQ(request.offset(layout().slot("dir")), -1);
  EXPECT_EQ(request.offset(layout().slot("st")), -1);
}

TEST(AovSlots, EveryAsksAllInDeclarationOrderEachChannelConsecutive) {
  const AovRequest every = AovRequest::every(layout());
  EXPECT_EQ(every.size(), 1 + 3 + 3 + 2);
  EXPECT_EQ(every.offset(layout().slot("k")), 0);
  EXPECT_EQ(every.offset(layout().slot("dir")), 1);
  EXPECT_EQ(every.offset(layout().slot("tint")), 4);
  EXPECT_EQ(every.offset(layout().slot("st")), 7);
}

TEST(AovSlots, AShadeResultKeepsOnlyTheSlotsItsRequestAsked) {
  AovRequest request(layout());
  request.ask(layout().slot("dir"));
  ShadeResult result;
  result.begin_aovs(&request);
  EXPECT_TRUE(result.wants(layout().slot("dir")));
  EXPECT_FALSE(result.wants(layout().slot("k")));
  result.write(layout().slot("k"), 5.0f);
  result.write(layout().slot("dir"), Vec3f(1, 2, 3));
  result.write(layout().slot("tint"), Rgb(7, 8, 9));
  result.write(layout().slot("st"), Vec2f(4, 6));
  EXPECT_EQ(result.aov_values, (std::vector<float>{1, 2, 3}));
  EXPECT_EQ(result.value(layout().slot("dir"), 2), 3.0f);
  EXPECT_EQ(result.value(layout().slot("k")), 0.0f);
  // The next point starts from zeros.
  result.begin_aovs(&request);
  EXPECT_EQ(result.aov_values, (std::vector<float>{0, 0, 0}));
  // Nothing asked: nothing stored.
  result.begin_aovs(nullptr);
  result.write(layout().slot("dir"), Vec3f(1, 2, 3));
  EXPECT_TRUE(result.aov_values.empty());
  EXPECT_FALSE(result.wants(layout().slot("dir")));
}

}  // namespace
}  // namespace limner
