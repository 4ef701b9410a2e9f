#pragma once

#include <QWidget>
#include <memory>
#include <vector>

#include "core/texturing/face_texture.h"

class QCheckBox;
class QComboBox;
class QLabel;

namespace cicerone::widgets {

class WallMosaicView;

/// The selected wall's mosaic: the texture of one of its faces with the outlines of the images
/// it was made from and the corner lines found in them, and what was done (method, images,
/// photometric quality, coverage, how far the images' corners are from the plan's).
class WallMosaicPanel : public QWidget {
  Q_OBJECT
 public:
  explicit WallMosaicPanel(QWidget* parent = nullptr);

  /// The textured faces of the last texturing run (none: nothing textured yet).
  void setTextures(std::shared_ptr<const std::vector<texturing::FaceTexture>> faces);
  /// The wall to show (0: none). Shows the face chosen before if the wall has it, else the
  /// other one.
  void setWall(int wall_id);
  void setSide(texturing::FaceSide side);

  int wall() const { return wall_; }
  texturing::FaceSide side() const { return side_; }
  const texturing::FaceTexture* face() const;  ///< the face shown, or null
  QString summary() const;
  WallMosaicView* view() const { return view_; }

 private:
  const texturing::FaceTexture* find(int wall, texturing::FaceSide side) const;
  void refresh();
  void showHover(bool inside, texturing::FacePoint p, const std::vector<int>& images);

  std::shared_ptr<const std::vector<texturing::FaceTexture>> faces_;
  int wall_ = 0;
  texturing::FaceSide side_ = texturing::FaceSide::Right;
  QLabel* summary_;
  QComboBox* side_box_;
  QCheckBox* outlines_;
  QCheckBox* corners_;
  WallMosaicView* view_;
  QLabel* hover_;
};

/// Median |offset| (m) of the face's corner lines from the plan's ends; NaN without any.
double medianCornerOffset(const texturing::FaceTexture& face);

}  // namespace cicerone::widgets
