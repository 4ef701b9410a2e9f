#pragma once

#include "app/edit_list_command.h"
#include "core/topology/topology_edit.h"

namespace cicerone::app {

/// One correction of the hybrid map on the undo stack.
using TopologyEditCommand = EditListCommand<topology::TopologyEdit>;

}  // namespace cicerone::app
