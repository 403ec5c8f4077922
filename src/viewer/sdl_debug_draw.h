#pragma once

#include <cstdint>
#include <vector>

#include "sim/debug_draw.h"
#include "viewer/view_transform.h"

struct SDL_Renderer;
struct SDL_Texture;
struct SDL_Vertex;

namespace exsim {

/// DebugDraw on an SDL_Renderer through a ViewTransform. The raster goes into streaming
/// textures of at most 'tile_cells' a side, and only tiles on screen are uploaded, so a big
/// map costs upload time in proportion to what is seen; lines, circles and dots are triangles
/// (SDL_RenderGeometry), clipped to the view's viewport.
class SdlDebugDraw final : public DebugDraw {
 public:
  /// Draws with 'renderer' (not owned; must outlive this).
  explicit SdlDebugDraw(SDL_Renderer* renderer, int tile_cells = 1024);
  ~SdlDebugDraw() override;
  SdlDebugDraw(const SdlDebugDraw&) = delete;
  SdlDebugDraw& operator=(const SdlDebugDraw&) = delete;

  /// The view used by the next calls.
  void setView(const ViewTransform& view) { view_ = view; }
  /// The view in use.
  const ViewTransform& view() const { return view_; }
  /// Cells uploaded into textures so far (for the stats line).
  std::uint64_t uploadedCells() const { return uploaded_cells_; }

  void raster(const GridGeometry& geometry, const std::vector<DebugColor>& pixels,
              std::uint64_t version) override;
  void polyline(const std::vector<Vec2>& points, DebugColor color, float width_px) override;
  void circle(Vec2 center, double radius_m, DebugColor color, bool filled) override;
  void points(const std::vector<Vec2>& points, DebugColor color, float size_px) override;

 private:
  struct Tile {
    int x0 = 0, y0 = 0, w = 0, h = 0;  // cells of the grid it covers
    SDL_Texture* texture = nullptr;    // made on first sight
    std::uint64_t version = 0;
    bool uploaded = false;
  };
  void resetTiles(const GridGeometry& geometry);
  void uploadTile(Tile& tile, const GridGeometry& geometry, const std::vector<DebugColor>& pixels);
  void flushTriangles();
  void pushQuad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, DebugColor color);

  SDL_Renderer* renderer_;
  int tile_cells_;
  ViewTransform view_;
  GridGeometry tiles_geometry_;
  std::vector<Tile> tiles_;
  std::uint64_t uploaded_cells_ = 0;
  std::vector<SDL_Vertex> vertices_;
};

}  // namespace exsim
