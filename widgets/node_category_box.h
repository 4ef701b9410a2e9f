#pragma once

#include <QComboBox>

#include "core/topology/node.h"

namespace cicerone::widgets {

/// The node categories (exhibit, room, door, corner, exit, other) to choose from, translated.
class NodeCategoryBox : public QComboBox {
  Q_OBJECT
 public:
  explicit NodeCategoryBox(QWidget* parent = nullptr);
  topology::NodeCategory category() const;
  void setCategory(topology::NodeCategory category);
};

}  // namespace cicerone::widgets
