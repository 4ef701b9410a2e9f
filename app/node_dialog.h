#pragma once

#include <QDialog>

#include "core/topology/node.h"

class QComboBox;
class QLineEdit;
class QPlainTextEdit;

namespace cicerone::widgets {
class NodeCategoryBox;
}

namespace cicerone::app {

/// Asks the curator for a new node's label, category and notes.
class NodeDialog : public QDialog {
  Q_OBJECT
 public:
  NodeDialog(const QString& title, const QString& default_label, QWidget* parent = nullptr);

  QString label() const;
  topology::NodeCategory category() const;
  QString notes() const;

 private:
  QLineEdit* label_;
  widgets::NodeCategoryBox* category_;
  QPlainTextEdit* notes_;
};

}  // namespace cicerone::app
