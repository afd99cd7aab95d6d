#include "baseplan/perception/tag_renderer.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/perception/tag_pose.h"
#include "tag36h11_code.h"

namespace baseplan::perception {
namespace {

constexpr int kCellPx = 16;  // source texture pixels per tag cell

}  // namespace

std::string TagRenderOptions::validate() const {
  std::ostringstream s;
  if (background < 0 || background > 255)
    s << "background must be in 0..255, got " << background;
  else if (extra_white_cells < 0)
    s << "extra_white_cells must be >= 0, got " << extra_white_cells;
  else if (supersampling < 1 || supersampling > 8)
    s << "supersampling must be in 1..8, got " << supersampling;
  else if (!(blur_sigma >= 0))
    s << "blur_sigma must be >= 0 [px], got " << blur_sigma;
  else if (!(noise_sigma >= 0))
    s << "noise_sigma must be >= 0, got " << noise_sigma;
  return s.str();
}

TagRender renderTags(const std::vector<TagPlacement>& tags, const CameraIntrinsics& intrinsics,
                     const TagRenderOptions& options) {
  const std::string src = "renderTags";
  if (const std::string e = intrinsics.validate(); !e.empty())
    throw InputError::field(src, "intrinsics", "valid intrinsics", e);
  if (const std::string e = options.validate(); !e.empty())
    throw InputError::field(src, "options", "valid options", e);
  const int ss = options.supersampling;
  cv::Mat canvas(intrinsics.height * ss, intrinsics.width * ss, CV_8UC1,
                 cv::Scalar(options.background));
  TagRender render;
  for (size_t i = 0; i < tags.size(); ++i) {
    const TagPlacement& tag = tags[i];
    const std::string field = "tags[" + std::to_string(i) + "]";
    const Tag36h11Code code = tag36h11Code(tag.id, src, field + ".id");
    if (!(tag.size > 0) || !std::isfinite(tag.size))
      throw InputError::field(src, field + ".size", "> 0 [m]", std::to_string(tag.size));
    const int n_code = code.cells.cols;  // one white cell around the black border included
    const int n = n_code + 2 * options.extra_white_cells;
    cv::Mat texture(n * kCellPx, n * kCellPx, CV_8UC1, cv::Scalar(255));
    for (int r = 0; r < n_code; ++r)
      for (int c = 0; c < n_code; ++c)
        texture(cv::Rect((c + options.extra_white_cells) * kCellPx,
                         (r + options.extra_white_cells) * kCellPx, kCellPx, kCellPx))
            .setTo(code.cells.at<uint8_t>(r, c));
    // The black square spans width_at_border cells and is `size` wide.
    const double half = 0.5 * tag.size * n / code.width_at_border;
    const double e = n * kCellPx - 0.5;  // far texture edge (pixel centres at integers)
    const cv::Point2f tex[4] = {
        {-0.5f, -0.5f}, {float(e), -0.5f}, {float(e), float(e)}, {-0.5f, float(e)}};
    const Eigen::Vector3d plane[4] = {
        {-half, half, 0}, {half, half, 0}, {half, -half, 0}, {-half, -half, 0}};
    cv::Point2f img[4];
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p_C = tag.X_CameraTag * plane[k];
      if (!(p_C.z() > 0.01))
        throw InputError::field(src, field + ".X_CameraTag",
                                "the tag in front of the camera (z > 0.01 m)",
                                "a corner at z = " + std::to_string(p_C.z()));
      const Eigen::Vector2d uv = intrinsics.project(p_C);
      img[k] = {float(ss * (uv.x() + 0.5) - 0.5), float(ss * (uv.y() + 0.5) - 0.5)};
    }
    const cv::Mat H = cv::getPerspectiveTransform(tex, img);
    cv::warpPerspective(texture, canvas, H, canvas.size(), cv::INTER_LINEAR,
                        cv::BORDER_TRANSPARENT);
    TagGroundTruth gt;
    gt.id = tag.id;
    gt.size = tag.size;
    gt.X_CameraTag = tag.X_CameraTag;
    for (int k = 0; k < 4; ++k)
      gt.corners[k] = intrinsics.project(tag.X_CameraTag * tagCorner(k, tag.size));
    render.tags.push_back(gt);
  }
  cv::Mat image;
  if (ss > 1)
    cv::resize(canvas, image, {intrinsics.width, intrinsics.height}, 0, 0, cv::INTER_AREA);
  else
    image = canvas;
  cv::Mat f;
  image.convertTo(f, CV_32F);
  if (options.blur_sigma > 0) cv::GaussianBlur(f, f, {0, 0}, options.blur_sigma);
  if (options.noise_sigma > 0) {
    cv::Mat noise(f.size(), CV_32F);
    cv::RNG rng(options.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, options.noise_sigma);
    f += noise;
  }
  f.convertTo(render.image, CV_8U);  // rounds and saturates
  return render;
}

}  // namespace baseplan::perception
