#pragma once
// Precompiled for every test executable: GoogleTest and the standard headers the tests use, so
// that two cores parse them once per executable instead of once per file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>
