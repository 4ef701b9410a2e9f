#pragma once

#include <QPixmap>
#include <QWidget>
#include <vector>

#include "core/texturing/face_texture.h"

namespace cicerone::widgets {

/// One textured wall face as the curator would see it standing in front of it (a left face is
/// shown mirrored back): the texture, the seen-but-untextured texels in orange, the unseen ones
/// grey, each image's outline on the face and the vertical lines found where the face's ends
/// should be (magenta) against the plan's ends (cyan). Wheel to zoom, drag to pan, double click
/// to fit.
class WallMosaicView : public QWidget {
  Q_OBJECT
 public:
  explicit WallMosaicView(QWidget* parent = nullptr);

  /// The face to show (copied), or none.
  void setFace(const texturing::FaceTexture* face);
  void setShowOutlines(bool on);
  void setShowCornerLines(bool on);
  void fit();
  bool fitted() const { return fitted_; }

  /// Face point (m) <-> widget position, with the current zoom and pan.
  QPointF toWidget(double u, double v) const;
  texturing::FacePoint toFace(QPointF p) const;
  /// Images (frame indices) whose outline contains the face point.
  std::vector<int> imagesAt(const texturing::FacePoint& p) const;

  static QColor outlineColour(int k);
  static const QColor kCornerLineColour, kPlanEndColour, kUntexturedColour, kUnseenColour;

 signals:
  /// The cursor is over the face at p (m), over these images; `inside` false when it left it.
  void hovered(bool inside, texturing::FacePoint p, std::vector<int> images);

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void leaveEvent(QEvent*) override;

 private:
  void layoutFitted();  ///< scale and origin that show the whole face
  double faceLength() const;  ///< m, never 0
  double faceHeight() const;
  bool has_face_ = false;
  texturing::FaceSide side_ = texturing::FaceSide::Right;
  double length_ = 0.0, height_ = 0.0;
  std::vector<texturing::ImageOutline> outlines_;
  std::vector<texturing::CornerLine> corner_lines_;
  QPixmap texture_;
  bool show_outlines_ = true, show_corner_lines_ = true;
  bool fitted_ = true;  ///< follows the widget's size until she zooms or pans
  double scale_ = 1.0;  ///< px per metre
  QPointF origin_;      ///< widget position of the face's top-left corner as shown
  QPoint drag_from_;
  std::vector<int> hover_images_;
};

}  // namespace cicerone::widgets
