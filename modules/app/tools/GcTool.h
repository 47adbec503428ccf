#pragma once

// `splkit gc decode FILE`: a GameController packet (or a robot's return packet) from a file or standard
// input, decoded by teamcomm's codec and printed as JSON with the protocol's field names. For looking at
// captured packets and for checking what a robot would make of them.

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "teamcomm/GameControllerCodec.h"

namespace splkit {

// Reads FILE ("-" for standard input), decodes it and writes pretty JSON to out. Returns 0 on success;
// 1 with a message on err ("splkit gc decode FILE: length 117 bytes, expected 118") for a malformed
// packet or an unreadable file; 2 for an unsupported league or version.
int runGcDecode(const std::string& file, const std::string& league, int version, std::ostream& out,
                std::ostream& err, bool returnPacket = false, int returnVersion = 4);

// The JSON the tool prints, in wire order, numbers as numbers with readable names beside them.
nlohmann::ordered_json gameControlDataJson(const GameControlData& data);
nlohmann::ordered_json returnDataJson(const GameControlReturnData& data, int returnVersion);

}  // namespace splkit
