#include "slamnav/eval/TrajectoryPlot.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::eval {

namespace {
struct Canvas {
  Eigen::Vector2d lo, hi;
  double px_per_m = 1;
  int margin = 0, height = 0;
  cv::Point toPixel(const Eigen::Vector2d& p) const {  // image y grows downwards
    return {margin + int((p.x() - lo.x()) * px_per_m), height - margin - int((p.y() - lo.y()) * px_per_m)};
  }
};

Canvas fitCanvas(const std::vector<Eigen::Vector2d>& pts, const PlotOptions& o) {
  Canvas c;
  c.lo = c.hi = pts.front();
  for (const auto& p : pts) {
    c.lo = c.lo.cwiseMin(p);
    c.hi = c.hi.cwiseMax(p);
  }
  const Eigen::Vector2d span = (c.hi - c.lo).cwiseMax(Eigen::Vector2d(1e-3, 1e-3));
  c.px_per_m = o.size_px / std::max(span.x(), span.y());
  c.margin = o.margin_px;
  c.height = int(span.y() * c.px_per_m) + 2 * o.margin_px + 50;
  return c;
}

// A 1, 2 or 5 x 10^k metre bar about a fifth of the drawing wide.
void drawScaleBar(cv::Mat& img, const Canvas& c, int width_px) {
  const double target_m = width_px / 5.0 / c.px_per_m;
  const double p10 = std::pow(10.0, std::floor(std::log10(target_m)));
  const double len_m = target_m >= 5 * p10 ? 5 * p10 : target_m >= 2 * p10 ? 2 * p10 : p10;
  const int x0 = c.margin, y = c.height - 34, x1 = x0 + int(len_m * c.px_per_m);
  cv::line(img, {x0, y}, {x1, y}, cv::Scalar(0, 0, 0), 2);
  cv::line(img, {x0, y - 4}, {x0, y + 4}, cv::Scalar(0, 0, 0), 2);
  cv::line(img, {x1, y - 4}, {x1, y + 4}, cv::Scalar(0, 0, 0), 2);
  char text[32];
  std::snprintf(text, sizeof text, "%g m", len_m);
  cv::putText(img, text, {x1 + 6, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

cv::Scalar errorColour(double e, double e_max) {  // BGR, blue -> green -> red
  const double s = e_max > 0 ? std::clamp(e / e_max, 0.0, 1.0) : 0.0;
  return s < 0.5 ? cv::Scalar(255 * (1 - 2 * s), 255 * 2 * s, 0) : cv::Scalar(0, 255 * (2 - 2 * s), 255 * (2 * s - 1));
}
}  // namespace

void writeTrajectoryPlot(const std::string& png_path, const Trajectory& est, const Trajectory& gt,
                         const AteResult& ate, const PlotOptions& options) {
  assert(ate.ok());
  std::vector<Eigen::Vector2d> gt_xy, est_xy;
  for (const auto& p : ate.pairs) {
    gt_xy.push_back(gt[p.gt].t_world_body.head<2>());
    est_xy.push_back(alignedPosition(ate, est[p.est]).head<2>());
  }
  std::vector<Eigen::Vector2d> all = gt_xy;
  for (const auto& p : est.poses()) all.push_back(alignedPosition(ate, p).head<2>());
  const Canvas c = fitCanvas(all, options);
  const int width = int((c.hi.x() - c.lo.x()) * c.px_per_m) + 2 * options.margin_px;
  cv::Mat img(c.height, std::max(width, 300), CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 1; i < gt_xy.size(); ++i)
    cv::line(img, c.toPixel(gt_xy[i - 1]), c.toPixel(gt_xy[i]), cv::Scalar(150, 150, 150), 2, cv::LINE_AA);
  // The whole estimate thin (it may hold far more poses than the ground truth), then the associated ones coloured.
  for (std::size_t i = 1; i < est.size(); ++i)
    cv::line(img, c.toPixel(alignedPosition(ate, est[i - 1]).head<2>()), c.toPixel(alignedPosition(ate, est[i]).head<2>()),
             cv::Scalar(200, 170, 170), 1, cv::LINE_AA);
  const double e_max = ate.translation_m.max;
  for (std::size_t i = 1; i < est_xy.size(); ++i)
    cv::line(img, c.toPixel(est_xy[i - 1]), c.toPixel(est_xy[i]), errorColour(ate.translation_errors_m[i], e_max), 2,
             cv::LINE_AA);
  cv::circle(img, c.toPixel(gt_xy.front()), 6, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);  // start
  drawScaleBar(img, c, width);
  char caption[160];
  std::snprintf(caption, sizeof caption, "grey: ground truth (o start); aligned estimate blue=0 .. red=%.3f m; ATE RMSE %.3f m", e_max,
                ate.translation_m.rmse);
  cv::putText(img, caption, {10, c.height - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) throw common::Error(png_path + ": cannot encode PNG");
  common::writeFileAtomically(png_path, std::string(png.begin(), png.end()));
}

}  // namespace slamnav::eval
