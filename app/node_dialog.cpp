#include "app/node_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPlainTextEdit>

namespace cicerone::app {

NodeDialog::NodeDialog(const QString& title, const QString& default_label, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(title);
  auto* form = new QFormLayout(this);
  label_ = new QLineEdit(default_label, this);
  label_->selectAll();
  category_ = new QComboBox(this);
  const std::pair<topology::NodeCategory, QString> categories[] = {
      {topology::NodeCategory::Exhibit, tr("exhibit")}, {topology::NodeCategory::Room, tr("room")},
      {topology::NodeCategory::Door, tr("door")},       {topology::NodeCategory::Corner, tr("corner")},
      {topology::NodeCategory::Exit, tr("exit")},       {topology::NodeCategory::Other, tr("other")}};
  for (const auto& [c, name] : categories) category_->addItem(name, int(c));
  notes_ = new QPlainTextEdit(this);
  notes_->setPlaceholderText(tr("What is here, for the exhibition"));
  notes_->setFixedHeight(70);
  form->addRow(tr("&Label"), label_);
  form->addRow(tr("&Category"), category_);
  form->addRow(tr("&Notes"), notes_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

QString NodeDialog::label() const { return label_->text().trimmed(); }
topology::NodeCategory NodeDialog::category() const {
  return topology::NodeCategory(category_->currentData().toInt());
}
QString NodeDialog::notes() const { return notes_->toPlainText(); }

}  // namespace cicerone::app
