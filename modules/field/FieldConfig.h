#pragma once

// Reads the field model from configuration (the 'field' section of config/fields/*.yaml), checking every
// value's range; errors name file:line.

#include "field/FieldDescription.h"
#include "framework/Config.h"

namespace splkit {

FieldDescription fieldFromConfig(const ConfigNode& field);

}  // namespace splkit
