#pragma once
// The console logger of ibsolve and ibpost: progress and information on stdout, warnings and
// errors on stderr, so that a script capturing the output (or a terminal with stdout sent to a
// file) still sees what went wrong. fibregen logs everything to stderr (its stdout stays free).

#include <spdlog/sinks/sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <string>
#include <utility>

namespace ibvalve {

// Passes the messages below `warn` to the sink it wraps.
class BelowWarningSink final : public spdlog::sinks::sink {
 public:
  explicit BelowWarningSink(spdlog::sink_ptr inner) : inner_(std::move(inner)) {}
  void log(const spdlog::details::log_msg& msg) override {
    if (msg.level < spdlog::level::warn) inner_->log(msg);
  }
  void flush() override { inner_->flush(); }
  void set_pattern(const std::string& pattern) override { inner_->set_pattern(pattern); }
  void set_formatter(std::unique_ptr<spdlog::formatter> formatter) override {
    inner_->set_formatter(std::move(formatter));
  }

 private:
  spdlog::sink_ptr inner_;
};

// Makes the split logger the default one (call once, before logging). Unnamed, like spdlog's
// own default logger, so that the messages look as before.
inline void use_console_logger() {
  auto out = std::make_shared<BelowWarningSink>(std::make_shared<spdlog::sinks::stdout_color_sink_mt>());
  auto err = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  err->set_level(spdlog::level::warn);
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("", spdlog::sinks_init_list{out, err}));
}

}  // namespace ibvalve
