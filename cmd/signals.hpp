// Signals, splice's policy: no temporary outlives the process. main calls
// install_signal_handlers() before any output or child process exists; a
// signal that ends splice (the 19 of formats::remove_temporaries_on_signals)
// removes the temporaries being written, then passes SIGTERM to every child
// registered through spawn.hpp and waits for it (up to 5 s, then SIGKILL), so
// the children remove their own before splice dies of the same signal:
// killing `splice golden check -j 4` leaves no temporary file behind.
#pragma once

namespace splice::cmd {

void install_signal_handlers();

}  // namespace splice::cmd
