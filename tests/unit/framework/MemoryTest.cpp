#include "framework/Clocks.h"
#include "framework/Memory.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "framework/Body.h"

using namespace splkit;

namespace {
struct Pose2 {
  double x = 0, y = 0, theta = 0;
  template <class V>
  void visit(V&& v) const {
    v("x", x), v("y", y), v("theta", theta);
  }
};
}  // namespace

TEST(Memory, ReadingANeverWrittenKeyIsATypedConditionNotACrash) {
  Memory memory;
  auto key = memory.key<double>("ball.distance");
  auto sample = memory.getData(key);
  EXPECT_EQ(sample.status(), ReadStatus::NotWrittenYet);
  EXPECT_FALSE(sample.written());
  EXPECT_DOUBLE_EQ(sample.valueOr(-1.0), -1.0);
  EXPECT_THROW(sample.value(), NotWrittenError);
  try {
    sample.value();
  } catch (const NotWrittenError& e) {
    EXPECT_EQ(e.key(), "ball.distance");
    EXPECT_NE(std::string(e.what()).find("double"), std::string::npos);
  }
}

TEST(Memory, InsertAndGetCarryValueTimeAndSequence) {
  Memory memory;
  LockstepClock clock;
  memory.setClock(&clock);
  clock.set(fromMilliseconds(40));
  memory.insertData("robot.pose", Pose2{1.0, 2.0, 0.5});
  clock.set(fromMilliseconds(52));
  memory.insertData("robot.pose", Pose2{1.5, 2.0, 0.5});
  auto s = memory.getData<Pose2>("robot.pose");
  ASSERT_TRUE(s.written());
  EXPECT_DOUBLE_EQ(s->x, 1.5);
  EXPECT_EQ(s.writeTime(), fromMilliseconds(52));
  EXPECT_EQ(s.sequence(), 2u);
}

// A declared key (framework/KeyName.h) brings its type: registering, finding and reading by it need no
// type spelled at the call, and the name it declares is the name in memory.
TEST(Memory, DeclaredKeysCarryTheirNameAndType) {
  static constexpr KeyName<double> kGain{"test.gain"};
  Memory memory;
  EXPECT_FALSE(memory.hasKey(kGain));
  const Key<double> key = memory.key(kGain);
  memory.insertData(key, 2.5);
  EXPECT_TRUE(memory.hasKey(kGain));
  EXPECT_TRUE(memory.hasKey("test.gain"));
  EXPECT_EQ(memory.existingKey(kGain).id(), key.id());
  const auto sample = memory.getData(kGain);
  ASSERT_TRUE(sample.written());
  EXPECT_DOUBLE_EQ(*sample, 2.5);
  EXPECT_THROW(memory.getData<int>("test.gain"), MemoryError);
}

TEST(Memory, TypeMismatchOnANameIsAnErrorAtRegistration) {
  Memory memory;
  memory.key<double>("x");
  EXPECT_NO_THROW(memory.key<double>("x"));
  try {
    memory.key<int>("x");
    FAIL();
  } catch (const MemoryError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'x'"), std::string::npos);
    EXPECT_NE(what.find("double"), std::string::npos);
    EXPECT_NE(what.find("int"), std::string::npos);
  }
  EXPECT_THROW(memory.getData<float>("x"), MemoryError);
  EXPECT_THROW(memory.getData<double>("unknown"), MemoryError);
}

TEST(Memory, IntrospectionListsKeysWithTypeOwnerAndLastWrite) {
  Memory memory;
  memory.insertData("a", 3);
  memory.key<std::string>("b");
  memory.insertData("v", Eigen::Vector3d(1, 2, 3));
  const auto keys = memory.listKeys();
  ASSERT_EQ(keys.size(), 3u);
  EXPECT_EQ(keys[0].name, "a");
  EXPECT_EQ(keys[0].type, "int");
  EXPECT_EQ(keys[0].owner, "external");
  EXPECT_TRUE(keys[0].written);
  EXPECT_FALSE(keys[1].written);
  const auto dump = memory.dump();
  EXPECT_EQ(dump["a"]["value"], 3);
  EXPECT_TRUE(dump["b"]["value"].is_null());
  EXPECT_EQ(dump["v"]["value"], nlohmann::json({1.0, 2.0, 3.0}));
  EXPECT_EQ(memory.getDataJson("v"), nlohmann::json({1.0, 2.0, 3.0}));
  EXPECT_THROW(memory.getDataJson("b"), NotWrittenError);
}

TEST(Memory, JsonDumpOfStructsVectorsAndMatrices) {
  Memory memory;
  memory.insertData("pose", Pose2{1, 2, 3});
  memory.insertData("list", std::vector<int>{4, 5});
  Eigen::Matrix2d m;
  m << 1, 2, 3, 4;
  memory.insertData("m", m);
  EXPECT_EQ(memory.getDataJson("pose"), nlohmann::json({{"x", 1.0}, {"y", 2.0}, {"theta", 3.0}}));
  EXPECT_EQ(memory.getDataJson("list"), nlohmann::json({4, 5}));
  EXPECT_EQ(memory.getDataJson("m"), nlohmann::json({{1.0, 2.0}, {3.0, 4.0}}));
}

TEST(Memory, AfterFreezeOnlyTheOwnerWritesAndOthersSeeItAfterPublishAndAcquire) {
  Memory memory;
  auto k = memory.key<int>("motion.counter");
  memory.freeze({"action", "planning"}, {{k.id(), 1}});
  MemoryView& action = memory.view(1);
  MemoryView& planning = memory.view(2);
  action.write(k, 7);
  EXPECT_EQ(action.read(k).value(), 7);      // its own write, at once
  EXPECT_FALSE(planning.read(k).written());  // nothing published yet
  action.publish();
  EXPECT_FALSE(planning.read(k).written());  // snapshot is held until the next acquire
  EXPECT_EQ(planning.acquire(), 1);
  EXPECT_EQ(planning.read(k).value(), 7);
  EXPECT_THROW(planning.write(k, 1), MemoryError);
  EXPECT_THROW(memory.insertData(k, 1), MemoryError);  // the external side does not own it either
  EXPECT_EQ(memory.getData(k).value(), 7);
  EXPECT_EQ(memory.ownerOf("motion.counter"), "action");
}

TEST(Memory, ValuesWrittenBeforeFreezeBecomeTheOwnersInitialValues) {
  Memory memory;
  memory.insertData("gain", 0.25);
  auto k = memory.key<double>("gain");
  memory.freeze({"planning"}, {{k.id(), 1}});
  EXPECT_DOUBLE_EQ(memory.view(1).read(k).value(), 0.25);
  EXPECT_DOUBLE_EQ(memory.getData(k).value(), 0.25);
}

TEST(Memory, NoNewKeysAfterFreeze) {
  Memory memory;
  memory.key<int>("a");
  memory.freeze({"t"}, {});
  EXPECT_NO_THROW(memory.key<int>("a"));
  EXPECT_THROW(memory.key<int>("b"), MemoryError);
}

TEST(Memory, ASnapshotIsConsistentAcrossKeysOfOneProducer) {
  // A writer keeps two keys equal in every cycle; a reader must never see them differ.
  Memory memory;
  auto a = memory.key<std::int64_t>("a");
  auto b = memory.key<std::int64_t>("b");
  memory.freeze({"writer", "reader"}, {{a.id(), 1}, {b.id(), 1}});
  MemoryView& w = memory.view(1);
  MemoryView& r = memory.view(2);
  std::atomic<bool> done{false};
  std::thread reader([&] {
    std::int64_t last = -1;
    while (!done.load()) {
      r.acquire();
      auto ra = r.read(a);
      auto rb = r.read(b);
      if (!ra.written()) continue;
      ASSERT_EQ(ra.value(), rb.value());
      ASSERT_GE(ra.value(), last);  // never goes back in time
      last = ra.value();
    }
  });
  for (std::int64_t i = 0; i < 200000; ++i) {
    w.write(a, i);
    w.write(b, i);
    w.publish();
  }
  done = true;
  reader.join();
}

TEST(Memory, LargeValuesPassAsSharedBuffersWithoutCopy) {
  Memory memory;
  using Image = std::shared_ptr<const std::vector<std::uint8_t>>;
  auto k = memory.key<Image>("camera.top");
  memory.freeze({"perception", "planning"}, {{k.id(), 1}});
  auto pixels = std::make_shared<const std::vector<std::uint8_t>>(640 * 480 * 2, 128);
  const std::uint8_t* address = pixels->data();
  memory.view(1).write(k, Image(pixels));
  memory.view(1).publish();
  memory.view(2).acquire();
  EXPECT_EQ(memory.view(2).read(k).value()->data(), address);
}

TEST(Memory, DigestFollowsTheWritesAndOnlyThem) {
  auto run = [](int value) {
    Memory memory;
    auto k = memory.key<int>("k");
    memory.freeze({"t"}, {{k.id(), 1}});
    for (int i = 0; i < 10; ++i) {
      memory.view(1).setTime(i * 1000);
      memory.view(1).write(k, i == 5 ? value : i);
      memory.view(1).publish();
    }
    return memory.digest();
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(Memory, InsideACycleContextInsertDataGoesToThatThreadsView) {
  Memory memory;
  auto k = memory.key<int>("k");
  memory.freeze({"t"}, {{k.id(), 1}});
  ExecutionContext ctx;
  ctx.memory = &memory;
  ctx.view = &memory.view(1);
  ctx.threadIndex = 1;
  {
    ScopedContext scope(ctx);
    memory.insertData(k, 42);
    EXPECT_EQ(memory.getData(k).value(), 42);
  }
  EXPECT_FALSE(memory.getData(k).written());  // not published yet
  memory.view(1).publish();
  EXPECT_EQ(memory.getData(k).value(), 42);
}
