#pragma once

// A memory key's name together with its C++ type. Each domain declares its keys once, as constants in one
// header (modules/<domain>/<Domain>Keys.h), and modules, runs and tools name a key only through them: the
// name is spelled in one place, and reading a key as another type than it is declared with does not compile.
//
//   namespace keys { inline constexpr KeyName<BallState> worldBall{"world.ball"}; }
//   Input<BallState> ball_{this, keys::worldBall};
//   memory.getData(keys::worldBall);

namespace splkit {

template <class T>
struct KeyName {
  using Type = T;
  const char* name;
};

}  // namespace splkit
