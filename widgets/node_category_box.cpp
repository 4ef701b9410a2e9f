#include "widgets/node_category_box.h"

namespace cicerone::widgets {

NodeCategoryBox::NodeCategoryBox(QWidget* parent) : QComboBox(parent) {
  const std::pair<topology::NodeCategory, QString> categories[] = {
      {topology::NodeCategory::Exhibit, tr("exhibit")}, {topology::NodeCategory::Room, tr("room")},
      {topology::NodeCategory::Door, tr("door")},       {topology::NodeCategory::Corner, tr("corner")},
      {topology::NodeCategory::Exit, tr("exit")},       {topology::NodeCategory::Other, tr("other")}};
  for (const auto& [c, name] : categories) addItem(name, int(c));
}

topology::NodeCategory NodeCategoryBox::category() const { return topology::NodeCategory(currentData().toInt()); }

void NodeCategoryBox::setCategory(topology::NodeCategory category) { setCurrentIndex(findData(int(category))); }

}  // namespace cicerone::widgets
