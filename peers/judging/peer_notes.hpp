// What lies behind each peer's findings, checked by hand against the
// library's source (peers/README.md quotes the programs that reproduce them),
// and what a user of that library should do instead: the words of the
// per-peer verdicts in reports/peers.md, whose numbers come from the run.
#pragma once

#include <string_view>

namespace ominus::peer {

struct PeerNotes {
  std::string_view cause;   // the line of the library's source, and why it errs
  std::string_view advice;  // what to call instead
};

// The notes of that peer, or null where there is nothing to say.
const PeerNotes* notes_for(std::string_view peer);

}  // namespace ominus::peer
