// The Embree device's error reporting: an error belongs to the thread whose
// call caused it (as Embree's own rtcGetDeviceError does), so one thread's
// failure never surfaces in another thread sharing the process's device.
#include "core/error.h"
#include "render/embree_scene.h"

#include <gtest/gtest.h>

#include <thread>

namespace limner {
namespace {

// An invalid geometry type: Embree reports RTC_ERROR_INVALID_ARGUMENT.
void cause_an_embree_error(const EmbreeDevice& device) {
  RTCGeometry geometry = rtcNewGeometry(device.get(), RTCGeometryType(9999));
  if (geometry) rtcReleaseGeometry(geometry);
}

TEST(EmbreeDevice, AnErrorIsRaisedOnceOnTheThreadThatCausedIt) {
  EmbreeDevice device;
  EXPECT_NO_THROW(device.check());
  cause_an_embree_error(device);
  try {
    device.check();
    ADD_FAILURE() << "the error was not raised";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::RenderFailure);
    EXPECT_NE(std::string(error.what()).find("Embree error"), std::string::npos) << error.what();
  }
  EXPECT_NO_THROW(device.check());  // raised once, then gone
}

TEST(EmbreeDevice, AnotherThreadsErrorIsNotRaisedHere) {
  const auto device = shared_embree_device();
  bool raised_there = false;
  std::thread other([&] {
    cause_an_embree_error(*device);
    try {
      device->check();
    } catch (const Error&) {
      raised_there = true;
    }
  });
  other.join();
  EXPECT_TRUE(raised_there);
  EXPECT_NO_THROW(device->check());

  // Left unchecked there, it still stays there.
  std::thread careless([&] { cause_an_embree_error(*device); });
  careless.join();
  EXPECT_NO_THROW(device->check());
}

TEST(EmbreeDevice, ErrorsStayWithTheirDevice) {
  EmbreeDevice first, second;
  cause_an_embree_error(first);
  EXPECT_NO_THROW(second.check());
  EXPECT_THROW(first.check(), Error);
}

}  // namespace
}  // namespace limner
