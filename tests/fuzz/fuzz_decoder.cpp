// libFuzzer target: any bytes through MessageDecoder (and the s-expression parser) must never crash or misreport.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rcss_client/protocol/decoder.hpp"
#include "rcss_client/protocol/landmarks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static rcss::protocol::MessageDecoder decoder;  // reused across inputs, as a receive loop reuses it
  static rcss::protocol::Message message;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (const auto err = decoder.decode(text, message)) {
    if (err->offset > size) std::abort();  // an error must point inside the message
    if (err->to_string().empty()) std::abort();
  } else {
    (void)rcss::protocol::message_name(message);
  }
  (void)rcss::protocol::find_landmark(text);
  return 0;
}
