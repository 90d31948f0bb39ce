#pragma once
// Private to agpush::sim: ProjectorShadowMask one row at a time on a
// disparity image, for ApplyDepthNoise, which has the disparities already
// and needs no image-sized mask.

#include "agpush/sim/depth_noise.h"

#include <cstdint>
#include <vector>

namespace agpush::sim::detail {

// Owns the scratch of one image's shadow search: the projector's row buffer
// and the sub-pixel left silhouettes found in a first pass over the image.
class ProjectorShadowFinder {
 public:
  // `disparity` holds fb / z per pixel of an image taken with `camera` (fb
  // = fx · baseline), row-major, NaN for invalid pixels; pixels nearer than
  // camera.near, which the sensor cannot measure, count as invalid too.
  ProjectorShadowFinder(const std::vector<float>& disparity, const CameraIntrinsics& camera,
                        const NoiseOptions& options);

  // ProjectorShadowMask's answer for row v, one byte per pixel into
  // `shadowed`; `d` must hold row v as the constructor saw it.
  void Row(int v, const float* d, std::uint8_t* shadowed);

 private:
  struct Jump {
    int v, u;    // between pixels u and u + 1 of row v, the nearer surface on the right
    float edge;  // the edge's sub-pixel column
  };
  void FindLeftSilhouettes(const std::vector<float>& disparity, int height);
  bool OneSurface(const float* d, int u) const;
  void RefineChain(const std::vector<int>& chain);
  struct EdgePoint {
    float q, d;  // projector column (without the offset) and disparity
  };
  EdgePoint NearSurfaceAtEdge(const float* d, int n, int inward, float edge) const;

  // What pixel u adds to the projector's row (see Row).
  struct Piece {
    enum Kind : std::uint8_t { kNothing, kEnd, kSurface, kJump };
    Kind kind = kNothing;
    bool open_left = false;  // no left neighbour: half a pixel to the left too
    float q = 0;             // the pixel's projector column
    float lo = 0, hi = 0;    // the columns its pieces reach
    float edge_q = 0, edge_d = 0;  // kJump: the near surface's end
  };

  bool Valid(float d) const { return d > 0 && d <= largest_; }  // false for NaN

  // Row's passes (see there).
  struct Pixels {
    int begin, end;  // the pixels [begin, end) of the row that need the passes
  };
  struct Columns {
    int first, last;  // projector columns [first, last] (with the offset); last < 0: none
  };
  bool PixelsToPass(const float* d, Pixels* pixels) const;
  void BuildPieces(int v, const float* d, Pixels pixels);
  Columns MarkCandidates(const float* d, Pixels pixels, std::uint8_t* shadowed);
  void TestCandidates(const float* d, Pixels pixels, Columns columns, std::uint8_t* shadowed);

  int width_;
  float fb_, largest_, tolerance_, jump_;
  int offset_ = 0;
  std::vector<float> buffer_;
  std::vector<Piece> pieces_;  // one row's
  std::vector<float> reach_;   // one row's: least column reached from pixel u on
  std::vector<Jump> jumps_;     // by row, then column
  std::vector<int> row_start_;  // jumps_ of row v: [row_start_[v], row_start_[v + 1])
};

}  // namespace agpush::sim::detail
