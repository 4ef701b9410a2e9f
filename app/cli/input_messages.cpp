#include "app/cli/input_messages.h"

#include "core/io/carmen_reader.h"
#include "core/io/session_store.h"

namespace cicerone::cli {

Result<InputMessages> readLogMessages(const std::string& path) {
  auto log = io::readCarmenLog(path);
  if (!log) return log.error();
  InputMessages in;
  in.messages = std::move(log->messages);
  for (const auto& issue : log->issues) in.issues.push_back(issue.toString());
  return in;
}

Result<InputMessages> readSessionMessages(const std::string& path) {
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadOnly);
  if (!store) return store.error();
  InputMessages in;
  auto messages = (*store)->readAllMessages(&in.issues);
  if (!messages) return messages.error();
  in.messages = std::move(*messages);
  return in;
}

}  // namespace cicerone::cli
