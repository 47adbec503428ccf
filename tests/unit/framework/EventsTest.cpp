#include <gtest/gtest.h>

#include <thread>

#include "framework/Clocks.h"
#include "framework/Memory.h"

using namespace splkit;

TEST(Events, SubscribersInTheRaisersThreadRunAtOnceWithTimeAndSequence) {
  Memory memory;
  LockstepClock clock;
  memory.setClock(&clock);
  auto fallen = memory.declareEvent<int>("robot.fallen");
  std::vector<EventRecord<int>> got;
  memory.subscribeToEvent<int>(fallen, [&](const EventRecord<int>& r) { got.push_back(r); });
  clock.set(1000);
  memory.raiseEvent(fallen, 1);
  clock.set(2000);
  memory.raiseEvent(fallen, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[1].value, 2);
  EXPECT_EQ(got[1].time, 2000);
  EXPECT_EQ(got[1].sequence, 2u);
}

TEST(Events, EventsKeepABoundedHistoryMicroEventsKeepNone) {
  Memory memory;
  auto e = memory.declareEvent<int>("e", 3);
  auto micro = memory.declareMicroEvent<int>("m");
  int microCalls = 0;
  memory.subscribeToEvent<int>(micro, [&](const EventRecord<int>&) { ++microCalls; });
  for (int i = 0; i < 5; ++i) {
    memory.raiseEvent(e, i);
    memory.raiseEvent(micro, i);
  }
  const auto h = memory.events().history(e);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h.front().value, 2);
  EXPECT_EQ(h.back().value, 4);
  EXPECT_TRUE(memory.events().history(micro).empty());
  EXPECT_EQ(microCalls, 5);
}

TEST(Events, QueuedSubscribersRunWhenTheirMailboxIsDelivered) {
  Memory memory;
  auto e = memory.declareEvent<std::string>("say");
  Mailbox mailbox;
  std::vector<std::string> got;
  memory.subscribeToEvent<std::string>(
      e, [&](const EventRecord<std::string>& r) { got.push_back(r.value); }, Delivery::queuedTo(mailbox));
  std::thread raiser([&] {
    memory.raiseEvent(e, std::string("a"));
    memory.raiseEvent(e, std::string("b"));
  });
  raiser.join();
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(mailbox.deliver(), 2u);
  EXPECT_EQ(got, (std::vector<std::string>{"a", "b"}));
}

TEST(Events, TypeMismatchAndUnknownEventsAreErrors) {
  Memory memory;
  memory.declareEvent<int>("e");
  EXPECT_NO_THROW(memory.declareEvent<int>("e"));
  EXPECT_THROW(memory.declareEvent<double>("e"), MemoryError);
  EXPECT_THROW(memory.declareMicroEvent<int>("e"), MemoryError);
  EXPECT_THROW(memory.events().event<int>("nope"), MemoryError);
  EXPECT_THROW(memory.events().subscribeToEvent("nope", [](Time) {}), MemoryError);
}

TEST(Events, UnsubscribeStopsDeliveryAndListEventsCounts) {
  Memory memory;
  auto e = memory.declareEvent<int>("e");
  int calls = 0;
  const auto id = memory.subscribeToEvent<int>(e, [&](const EventRecord<int>&) { ++calls; });
  memory.raiseEvent(e, 1);
  memory.events().unsubscribe(id);
  memory.raiseEvent(e, 2);
  EXPECT_EQ(calls, 1);
  const auto list = memory.events().listEvents();
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].raised, 2u);
  EXPECT_EQ(list[0].subscribers, 0u);
}

TEST(Mailbox, DeliveryOrderIsByTickThenPosterThenPostOrder) {
  Mailbox box;
  std::vector<int> order;
  auto postAs = [&](std::uint64_t tick, int poster, int tag) {
    ExecutionContext ctx;
    ctx.tick = tick;
    ctx.threadIndex = poster;
    ScopedContext scope(ctx);
    box.post([&order, tag] { order.push_back(tag); });
  };
  postAs(2, 1, 4);
  postAs(1, 2, 3);
  postAs(1, 1, 1);
  postAs(1, 1, 2);
  EXPECT_EQ(box.pending(), 4u);
  box.deliver();
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3, 4}));
}
