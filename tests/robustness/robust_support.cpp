#include "robustness/robust_support.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <stdexcept>
#include <string>

#include "support/files.hpp"

extern char** environ;

namespace solwave::test {

namespace {

std::string temp_path(const char* what) {
  std::string path = std::string("/tmp/solwave-robust-") + what + "-XXXXXX";
  const int fd = mkstemp(path.data());
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  close(fd);
  return path;
}

}  // namespace

ProgramOutcome run_with_input(const std::vector<std::string>& argv, std::string_view input,
                              const std::vector<std::string>& env) {
  const std::string in_path = temp_path("in"), out_path = temp_path("out"),
                    err_path = temp_path("err");
  {
    std::ofstream in(in_path, std::ios::binary);
    in.write(input.data(), static_cast<std::streamsize>(input.size()));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, in_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_TRUNC, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_TRUNC, 0);
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  std::vector<char*> environment;
  for (char** entry = environ; *entry; ++entry) environment.push_back(*entry);
  for (const std::string& entry : env) environment.push_back(const_cast<char*>(entry.c_str()));
  environment.push_back(nullptr);
  pid_t pid = 0;
  const int spawned =
      posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environment.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error("cannot run " + argv[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  ProgramOutcome outcome;
  outcome.out = read_file(out_path);
  outcome.err = read_file(err_path);
  outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  for (const std::string& path : {in_path, out_path, err_path}) unlink(path.c_str());
  return outcome;
}

std::string reference_program(const std::string& name) {
  const std::string path = std::string(SOLWAVE_REFERENCE_DIR) + "/solwave-" + name;
  return access(path.c_str(), X_OK) == 0 ? path : std::string();
}

std::vector<std::string> cards_of(const std::string& deck) {
  std::vector<std::string> cards;
  std::size_t start = 0;
  while (start < deck.size()) {
    std::size_t end = deck.find('\n', start);
    if (end == std::string::npos) end = deck.size();
    cards.push_back(deck.substr(start, end - start));
    start = end + 1;
  }
  return cards;
}

std::string deck_of(const std::vector<std::string>& cards, std::size_t count) {
  std::string deck;
  for (std::size_t i = 0; i < count && i < cards.size(); ++i) deck += cards[i] + "\n";
  return deck;
}

std::string gfortran_read_at(const std::string& gfortran_stderr) {
  // The line of each READ, found in the listing itself.
  static const std::map<int, std::string> reads = [] {
    std::map<int, std::string> lines;
    std::ifstream listing(std::string(SOLWAVE_SOURCE_DIR) + "/legacy/solwave.f");
    std::string line;
    for (int number = 1; std::getline(listing, line); ++number) {
      if (line.find("READ 1003,") != std::string::npos) lines[number] = "1003";
      if (line.find("READ 1001,N,") != std::string::npos) lines[number] = "1001 N";
      if (line.find("READ 1002,") != std::string::npos) lines[number] = "1002";
      if (line.find("READ 1001,IV,") != std::string::npos) lines[number] = "1001 IV";
      if (line.find("READ 1004,") != std::string::npos) lines[number] = "1004";
    }
    return lines;
  }();
  static const std::regex at_line("At line ([0-9]+) of file");
  std::smatch match;
  if (!std::regex_search(gfortran_stderr, match, at_line)) return {};
  const auto found = reads.find(std::stoi(match[1]));
  return found == reads.end() ? std::string() : found->second;
}

std::string solwave_read_in(const std::string& message) {
  // "... read as N by FORMAT 1001 (16I5): ..." or "end of deck: READ 1001
  // needs a card for N; ..." or "... needs a card, even for an empty list".
  static const std::regex bad_field(" read as (\\S+) by FORMAT ([0-9]+) ");
  static const std::regex end_of_deck("READ ([0-9]+) needs a card(?: for ([^;]+))?");
  std::smatch match;
  std::string label, variable;
  if (std::regex_search(message, match, bad_field)) {
    variable = match[1];
    label = match[2];
  } else if (std::regex_search(message, match, end_of_deck)) {
    label = match[1];
    variable = match[2];
  } else {
    return {};
  }
  if (label != "1001") return label;
  if (variable == "N" || variable == "ITEN" || variable == "IEND") return "1001 N";
  if (variable == "IV" || variable == "JV" || variable == "JV2") return "1001 IV";
  return "1001 ?";
}

}  // namespace solwave::test
