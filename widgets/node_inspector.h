#pragma once

#include <QWidget>
#include <memory>
#include <vector>

#include "core/topology/node.h"

class QComboBox;
class QGridLayout;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace cicerone::topology {
class HybridMap;
}

namespace cicerone::widgets {

class NodeCategoryBox;

/// The selected node of the hybrid map: what it is, where it is, its label, category and notes,
/// and the curator's corrections (relabel, delete, merge another node into it, connect it to
/// another). It only asks: the owner turns the requests into undoable edits.
class NodeInspector : public QWidget {
  Q_OBJECT
 public:
  explicit NodeInspector(QWidget* parent = nullptr);

  /// The map shown (a newer snapshot); keeps the selection if the node is still there.
  void setMap(std::shared_ptr<const topology::HybridMap> map);
  void setNode(int id);
  int node() const { return node_; }

 signals:
  void relabelRequested(int id, const QString& label, cicerone::topology::NodeCategory category,
                        const QString& notes);
  void deleteRequested(int id);
  /// `other` is merged into `kept` (one place registered twice).
  void mergeRequested(int kept, int other);
  void connectRequested(int id, int other);

 private:
  void refresh();
  void fillOthers();
  void showViews(const topology::Node& node);
  int otherNode() const;

  std::shared_ptr<const topology::HybridMap> map_;
  int node_ = 0;
  QLabel* title_;
  QLabel* pose_;
  QLineEdit* label_;
  NodeCategoryBox* category_;
  QPlainTextEdit* notes_;
  QPushButton* apply_;
  QComboBox* other_;
  QPushButton* merge_;
  QPushButton* connect_;
  QPushButton* delete_;
  QLabel* views_caption_;
  QGridLayout* views_grid_;
  std::vector<QLabel*> view_labels_;
  const void* views_shown_ = nullptr;  ///< the NodeViews the thumbnails were made from
  /// The node the fields were loaded for: while she types in them, a new snapshot leaves them.
  int fields_for_ = 0;
};

}  // namespace cicerone::widgets
