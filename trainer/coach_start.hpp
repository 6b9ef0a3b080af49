// CoachStart: the evaluator's offline-coach (trainer) connection: kick-off, and on minisim holding the clock first.
//
// Exchange (datagrams NUL-terminated): -> (init (version 15))  <- (init ok) from the coach's own server port
// -> (eye on)  <- (ok eye on) ... (think)     (synchronous mode: the server now waits for this client's (done))
// -> (start)  <- (ok start)   -> (eye off)  <- (ok eye off)   -> (done)
#pragma once

#include <netinet/in.h>

#include <string>

namespace trainer {

/// An offline-coach connection to a server on 127.0.0.1; keeps its socket until destroyed. Every call that waits
/// for an answer returns false with `error` set when it does not come within its time.
class CoachStart {
 public:
  CoachStart() = default;
  CoachStart(const CoachStart&) = delete;
  CoachStart& operator=(const CoachStart&) = delete;
  ~CoachStart();

  /// Sends (init (version 15)) to `coach_port` every 300 ms until (init ok) arrives, within `timeout_s` seconds;
  /// later commands go to the port that answered.
  bool connect(int coach_port, double timeout_s, std::string& error);
  /// Sends `command` (resent every 300 ms: it must be idempotent) until a datagram starting with `reply` arrives.
  bool request(const std::string& command, const std::string& reply, double timeout_s, std::string& error);
  /// Waits for a datagram starting with `prefix` (others are skipped), without sending anything.
  bool await(const std::string& prefix, double timeout_s, std::string& error);
  /// Sends `command` once, expecting no reply; false when it could not be sent.
  bool send(const std::string& command);
  /// connect() then request("(start)", "(ok start)"): the kick-off of a match whose players have all joined.
  bool start(int coach_port, double timeout_s, std::string& error);

 private:
  int fd_ = -1;
  sockaddr_in server_{};
};

}  // namespace trainer
