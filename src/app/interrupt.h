// SIGINT and SIGTERM during `limner render`: the first one asks the render
// to stop (the tile loop polls it, a sequence stops between frames), so the
// temporary file of the frame being written is removed by its owner and the
// command exits with 128 + the signal (130, 143) instead of dying with a
// partial file behind it. A second signal kills at once (the handler resets
// itself), for a process stuck somewhere that does not poll.
#pragma once

namespace limner::app {

void catch_interrupts();
// The signal that asked to stop, or 0.
int interrupt_signal();
// "SIGINT" / "SIGTERM".
const char* interrupt_name(int signal);

}  // namespace limner::app
