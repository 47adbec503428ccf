#include "framework/Services.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <type_traits>

namespace splkit {
namespace {

struct Model {
  int value = 0;
};
struct Network {
  int sent = 0;
};

TEST(Services, AnUnprovidedServiceIsNull) {
  const Services services;
  EXPECT_EQ(services.find<Model>(), nullptr);
  EXPECT_EQ(services.find<const Model>(), nullptr);
}

TEST(Services, AConstServiceIsFoundAsConstOnly) {
  const Model model{7};
  Services services;
  services.provide<const Model>(&model);
  const Model* found = services.find<const Model>();
  static_assert(std::is_same_v<decltype(services.find<const Model>()), const Model*>);
  ASSERT_EQ(found, &model);
  EXPECT_EQ(found->value, 7);
  // Asking for it as mutable would hand out a const object for writing.
  EXPECT_THROW(services.find<Model>(), std::logic_error);
}

TEST(Services, AMutableServiceIsFoundEitherWay) {
  Network network;
  Services services;
  services.provide<Network>(&network);
  services.find<Network>()->sent = 3;
  EXPECT_EQ(network.sent, 3);
  EXPECT_EQ(services.find<const Network>(), &network);
}

TEST(Services, ProvidingAgainReplacesTheServiceAndItsConstness) {
  Model first{1};
  const Model second{2};
  Services services;
  services.provide<Model>(&first);
  services.provide<const Model>(&second);
  EXPECT_EQ(services.find<const Model>(), &second);
  EXPECT_THROW(services.find<Model>(), std::logic_error);
  services.provide<Model>(&first);
  EXPECT_EQ(services.find<Model>(), &first);
}

TEST(Services, ServicesOfDifferentTypesAreKeptApart) {
  const Model model{4};
  Network network;
  Services services;
  services.provide<const Model>(&model);
  services.provide<Network>(&network);
  EXPECT_EQ(services.find<const Model>(), &model);
  EXPECT_EQ(services.find<Network>(), &network);
}

}  // namespace
}  // namespace splkit
