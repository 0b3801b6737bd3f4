#include "sim/runner/summary_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace fleet::sim {
namespace {

namespace fs = std::filesystem;

class SummaryFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fleet-summary-file-" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  fs::path dir_;
  const std::string json_ = "{\n  \"outcome\": \"timeout\",\n  \"ticks\": 3\n}\n";
};

TEST_F(SummaryFile, IsWrittenWholeAndLeavesNoTemporaryFile) {
  const fs::path path = dir_ / "summary.json";
  EXPECT_EQ(write_summary_file(path.string(), json_), "");
  EXPECT_EQ(read(path), json_);
  EXPECT_FALSE(fs::exists(dir_ / "summary.json.tmp"));
}

TEST_F(SummaryFile, AFailureNamesTheFileAndTheCause) {
  std::ofstream(dir_ / "plain") << "a regular file, not a directory";
  const fs::path path = dir_ / "plain" / "summary.json";
  EXPECT_EQ(write_summary_file(path.string(), json_), path.string() + ".tmp: Not a directory");
}

TEST_F(SummaryFile, WhatCannotBeWrittenGoesToStdoutAsOneLine) {
  std::ofstream(dir_ / "plain") << "x";
  const fs::path path = dir_ / "plain" / "summary.json";
  std::FILE* out = std::tmpfile();
  std::FILE* errors = std::tmpfile();
  ASSERT_NE(out, nullptr);
  ASSERT_NE(errors, nullptr);
  EXPECT_FALSE(save_summary(path.string(), json_, out, errors));
  const auto text = [](std::FILE* f) {
    std::rewind(f);
    std::string all;
    for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) all.push_back(static_cast<char>(c));
    std::fclose(f);
    return all;
  };
  EXPECT_EQ(text(out), "summary {\"outcome\":\"timeout\",\"ticks\":3}\n");
  EXPECT_EQ(text(errors), "fleet-sim: cannot write the summary: " + path.string() + ".tmp: Not a directory\n");
}

TEST_F(SummaryFile, AWrittenSummaryPrintsNothing) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  EXPECT_TRUE(save_summary((dir_ / "summary.json").string(), json_, out, out));
  EXPECT_EQ(std::ftell(out), 0);
  std::fclose(out);
}

}  // namespace
}  // namespace fleet::sim
