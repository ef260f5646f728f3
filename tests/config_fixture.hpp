// The scene parser's tests (tests/test_config*.cpp): the two complete scenes of tests/fixtures/
// and a fixture that parses text as scene.yaml in a temporary folder with a history file beside it.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fixtures.hpp"
#include "torslip/input/scene.hpp"

namespace torslip::testing {

namespace fs = std::filesystem;

// Every key of the Hertz form (tests/fixtures/config_every_key.yaml). The error tests change it one
// line at a time, so the line numbers in their expectations refer to that file.
inline const std::string kHertzScene = fixture_text("config_every_key.yaml");

// Every shape, both pressures, the rigid counter-body and the additional keys
// (tests/fixtures/config_every_shape.yaml).
inline const std::string kRegionScene = fixture_text("config_every_shape.yaml");

class Config : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("torslip_test_config_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "histories");
    write("histories/measured.csv", "# measured moment\n\n0.05\n  -0.02\n1.5e-1\n");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  static SceneConfig parse(const std::string& text) { return parse_scene(text, "scene.yaml", dir_.string()); }
  // The InputError that `text` raises (the test fails if it raises none).
  static InputError error_of(const std::string& text) {
    try {
      parse(text);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError(Mark{}, "", "none");
  }
  // `text` fails at `where` ("file:line:column") on the dotted `key`.
  static void expect_error(const std::string& text, const std::string& where, const std::string& key,
                           const std::string& words = "") {
    const InputError e = error_of(text);
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(where + ":", 0), 0u) << msg;
    // A message names its key unless the whole file is at fault.
    if (!key.empty()) {
      EXPECT_NE(msg.find("key '" + key + "'"), std::string::npos) << msg;
    }
    EXPECT_EQ(e.key(), key) << msg;
    if (!words.empty()) {
      EXPECT_NE(msg.find(words), std::string::npos) << msg;
    }
  }

  static inline fs::path dir_;
};

}  // namespace torslip::testing
