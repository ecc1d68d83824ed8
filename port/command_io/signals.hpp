// Termination signals: catch_termination_signals() makes SIGINT, SIGTERM
// and SIGHUP (those not ignored when the command started) only set a flag;
// the command polls termination_signal() between records, writes out
// everything printed so far, closes its output and calls
// die_of_termination_signal(), which re-raises the signal with its default
// action, so that the shell sees the signal's conventional status (130,
// 143, 129). While the command waits for input with every record already
// written (set_safe_to_die(true)), a signal ends it at once the same way.
#pragma once

namespace solwave::command_io {

// SIGINT, SIGTERM, SIGHUP set a flag instead of ending the command.
void catch_termination_signals();
// The signal caught, or 0.
int termination_signal();
// Ends the process by the signal caught, with its default action.
[[noreturn]] void die_of_termination_signal();
// Whether a signal may end the command at once: everything printed is out.
void set_safe_to_die(bool safe);

}  // namespace solwave::command_io
