// The bridge from spawn.cpp (whose <fcntl.h> declares ::splice(), hiding
// namespace splice) to formats/output.hpp's child registry.
#include <splice/formats/output.hpp>

#include "spawn.hpp"

std::size_t splice_register_child(pid_t pid) { return splice::formats::register_child(pid); }
void splice_unregister_child(std::size_t slot) { splice::formats::unregister_child(slot); }
