#include "core/pipeline/completion_status.h"

namespace cicerone::pipeline {

const char* completionPhaseName(CompletionStatus::Phase phase) {
  switch (phase) {
    case CompletionStatus::Phase::Off:
      return "off";
    case CompletionStatus::Phase::Planning:
      return "planning";
    case CompletionStatus::Phase::Driving:
      return "driving to an R-node";
    case CompletionStatus::Phase::Blocked:
      return "blocked, waiting";
    case CompletionStatus::Phase::LookingAround:
      return "looking around";
    case CompletionStatus::Phase::Done:
      return "done";
    case CompletionStatus::Phase::Stopped:
      return "stopped";
  }
  return "?";
}

}  // namespace cicerone::pipeline
