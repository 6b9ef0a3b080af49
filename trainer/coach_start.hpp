// Kick-off as rcssserver's offline coach: connect to the trainer port, send (start), confirm (ok start).
//
// Exchange (datagrams NUL-terminated): -> (init (version 15))  <- (init ok) from the coach's own server port
// -> (start)  <- (ok start)
#pragma once

#include <string>

namespace trainer {

/// An offline-coach connection that has asked the server to kick off; keeps its socket until destroyed.
class CoachStart {
 public:
  CoachStart() = default;
  CoachStart(const CoachStart&) = delete;
  CoachStart& operator=(const CoachStart&) = delete;
  ~CoachStart();

  /// Connects to 127.0.0.1:`coach_port` and sends (start); true when the server confirmed within `timeout_s`
  /// seconds, else false with `error` set.
  bool start(int coach_port, double timeout_s, std::string& error);

 private:
  int fd_ = -1;
};

}  // namespace trainer
