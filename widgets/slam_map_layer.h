#pragma once

#include <QGraphicsItemGroup>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

namespace cicerone::slam {
struct SlamMapView;
}

namespace cicerone::widgets {

/// Draws a live SLAM map into the map canvas: one image per submap (made once for a finished
/// submap, only moved when the pose graph moves it), submap outlines, the optimised trajectory
/// and the loop-closure constraints.
class SlamMapLayer {
 public:
  struct Groups {
    QGraphicsItemGroup* free_space;  ///< below everything else of SLAM
    QGraphicsItemGroup* walls;       ///< above all free space: no submap hides another's walls
    QGraphicsItemGroup* outlines;
    QGraphicsItemGroup* trajectory;
    QGraphicsItemGroup* loop_closures;
  };
  explicit SlamMapLayer(Groups groups);
  ~SlamMapLayer();

  void show(const slam::SlamMapView& view);
  void clear();
  std::size_t submapsShown() const { return items_.size(); }
  std::size_t loopClosuresShown() const { return loop_closures_shown_; }

 private:
  struct SubmapItems {
    QGraphicsPixmapItem* free_space = nullptr;
    QGraphicsPixmapItem* walls = nullptr;
    QGraphicsPathItem* outline = nullptr;
    const void* pixels = nullptr;  ///< identity of the pixels the image was made from
  };
  Groups groups_;
  std::map<int, SubmapItems> items_;
  QGraphicsPixmapItem* composite_free_;
  QGraphicsPixmapItem* composite_walls_;
  const void* composite_id_ = nullptr;
  QGraphicsPathItem* trajectory_;
  QGraphicsPathItem* closures_;
  std::size_t loop_closures_shown_ = 0;
};

}  // namespace cicerone::widgets
