// One WeightsPacket in a file: the acting networks alone (what the weights
// topic carries), for shipping a trained policy (models/) to evaluate and
// the robot bridge without a whole checkpoint. Format: the text header
//   FSWEIGHTS 1\n version V\n learner_updates U\n architecture A\n
//   checksum C\n bytes N\n
// then the N bytes of the blob (weights_codec.h).
#pragma once

#include <istream>
#include <string>

#include "flatslide/protocol.h"

namespace flatslide {

// Throws std::runtime_error when the file cannot be written.
void save_weights_file(const std::string& path, const protocol::WeightsPacket& packet);
// Throws std::runtime_error naming the file and what is wrong: unreadable,
// a bad header, a cut blob, a packet that fails protocol::validate (its
// checksum included). unpack_weights then checks it against an agent.
protocol::WeightsPacket load_weights_file(const std::string& path);
// The same from a seekable stream; errors name `name` (the fuzz harness).
protocol::WeightsPacket read_weights_file(std::istream& in, const std::string& name);

}  // namespace flatslide
