#pragma once

// Joint indices of the 25-element joint arrays motion works with, in LoLA's order (FACTS.md 2). motion is
// a plain library and cannot see framework's `Joint` enum; modules check at compile time that both agree
// (modules/robot/KinematicModel.cpp).

namespace splkit::motion::joint {

inline constexpr int HeadYaw = 0;
inline constexpr int HeadPitch = 1;
inline constexpr int LShoulderPitch = 2;
inline constexpr int LShoulderRoll = 3;
inline constexpr int LElbowYaw = 4;
inline constexpr int LElbowRoll = 5;
inline constexpr int LWristYaw = 6;
inline constexpr int LHipYawPitch = 7;
inline constexpr int LHipRoll = 8;
inline constexpr int LHipPitch = 9;
inline constexpr int LKneePitch = 10;
inline constexpr int LAnklePitch = 11;
inline constexpr int LAnkleRoll = 12;
inline constexpr int RHipRoll = 13;
inline constexpr int RHipPitch = 14;
inline constexpr int RKneePitch = 15;
inline constexpr int RAnklePitch = 16;
inline constexpr int RAnkleRoll = 17;
inline constexpr int RShoulderPitch = 18;
inline constexpr int RShoulderRoll = 19;
inline constexpr int RElbowYaw = 20;
inline constexpr int RElbowRoll = 21;
inline constexpr int RWristYaw = 22;
inline constexpr int LHand = 23;
inline constexpr int RHand = 24;
inline constexpr int Count = 25;

}  // namespace splkit::motion::joint
