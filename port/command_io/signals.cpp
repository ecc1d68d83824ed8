#include "command_io/signals.hpp"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <initializer_list>

namespace solwave::command_io {
namespace {

volatile std::sig_atomic_t caught_signal = 0;
volatile std::sig_atomic_t safe_to_die = 0;

extern "C" void on_termination_signal(int signal_number) {
  if (safe_to_die) {
    // Everything printed is out: end now, by the signal's default action
    // (delivered when this handler returns, the signal being blocked in it).
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  caught_signal = signal_number;
}

}  // namespace

void catch_termination_signals() {
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(signal_number, nullptr, &old) != 0) continue;
    if (old.sa_handler == SIG_IGN) continue;  // nohup, or a background job: stay ignored
    struct sigaction action {};
    action.sa_handler = &on_termination_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    ::sigaction(signal_number, &action, nullptr);
  }
}

int termination_signal() { return caught_signal; }

void die_of_termination_signal() {
  const int signal_number = caught_signal ? static_cast<int>(caught_signal) : SIGTERM;
  std::signal(signal_number, SIG_DFL);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signal_number);
  ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
  std::raise(signal_number);
  ::_exit(128 + signal_number);
}

void set_safe_to_die(bool safe) { safe_to_die = safe ? 1 : 0; }

}  // namespace solwave::command_io
