#include "app/node_dialog.h"

#include "widgets/node_category_box.h"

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
  category_ = new widgets::NodeCategoryBox(this);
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
  return category_->category();
}
QString NodeDialog::notes() const { return notes_->toPlainText(); }

}  // namespace cicerone::app
