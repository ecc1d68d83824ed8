// Every command on every input class of the fuzz corpora (fuzz/seeds and
// fuzz/regressions: FORMATs, edits, decks, card media, printouts, punch
// specs, and every input a fuzzer ever failed on), each given as a deck, a
// printout or a spec: whatever the bytes, the command ends with status 0,
// 1 or 2, never by a signal it was not sent (an abort is 134, a crash 139)
// and never past its time (timeout's 124).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/command.hpp"
#include "support/files.hpp"

namespace solwave::test {
namespace {

namespace fs = std::filesystem;
const fs::path kFuzz = fs::path(SOLWAVE_SOURCE_DIR) / "fuzz";
const std::string kSolwave = SOLWAVE_BINARY;

// The corpora whose first byte is the target's options (fuzz/targets.hpp):
// each such input is tried with it and without it.
bool has_options_byte(const std::string& target) {
  return target == "deck" || target == "card_reader" || target == "card_media" || target == "edit";
}

TEST(EveryCommand, EveryFuzzInputEndsInStatus0To2) {
  const fs::path dir =
      fs::temp_directory_path() / ("solwave-every-command-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<fs::path> inputs;
  int index = 0;
  for (const char* kind : {"seeds", "regressions"}) {
    if (!fs::is_directory(kFuzz / kind)) continue;
    for (const auto& target : fs::directory_iterator(kFuzz / kind)) {
      if (!target.is_directory()) continue;
      for (const auto& entry : fs::directory_iterator(target.path())) {
        if (!entry.is_regular_file()) continue;
        const std::string bytes = read_file(entry.path().string());
        const fs::path copy = dir / ("input-" + std::to_string(index++));
        std::ofstream(copy, std::ios::binary) << bytes;
        inputs.push_back(copy);
        if (has_options_byte(target.path().filename().string()) && !bytes.empty()) {
          const fs::path stripped = dir / ("input-" + std::to_string(index++));
          std::ofstream(stripped, std::ios::binary) << bytes.substr(1);
          inputs.push_back(stripped);
        }
      }
    }
  }
  ASSERT_GT(inputs.size(), 30u);
  const std::string out = (dir / "out").string();
  const std::vector<std::string> commands = {"run",
                                             "run --engine literal",
                                             "check",
                                             "plot -o " + out + ".svg",
                                             "analyze",
                                             "animate -o " + out + ".html",
                                             "cards show -o " + out + ".svg",
                                             "cards convert --to simh-cbn -o " + out + ".cbn",
                                             "punch -o " + out + ".deck",
                                             "diff"};
  int runs = 0;
  for (const fs::path& input : inputs) {
    for (const std::string& command : commands) {
      // diff compares the input with itself; the others read it once.
      const std::string operands =
          command == "diff" ? input.string() + " " + input.string() : input.string();
      const CommandOutcome o = run_shell("timeout 30 " + kSolwave + " " + command + " " + operands +
                                         " > /dev/null 2>&1 < /dev/null");
      ++runs;
      EXPECT_LE(o.status, 2) << "solwave " << command << " " << operands << " ("
                             << fs::file_size(input) << " bytes)";
    }
  }
  EXPECT_EQ(runs, static_cast<int>(inputs.size() * commands.size()));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace solwave::test
