#pragma once
// The drawing helpers that the scene, the plots and the run images share (private to
// sim/render): polylines and boxes in a view, text with a backdrop, number formats, the scale
// bar, the road.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "sim/render/run_data.hpp"
#include "sim/render/scene.hpp"

namespace sim::draw {

inline constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::vector<cv::Point> to_px(const planner::Polyline2& pts, const View& v);
void polyline(cv::Mat& img, const planner::Polyline2& pts, const View& v, const cv::Scalar& c,
              int thick);
void polygon(cv::Mat& img, const planner::Polyline2& pts, const View& v, const cv::Scalar& c);
planner::Polyline2 offset(const planner::Polyline2& p, double d);
void box(cv::Mat& img, const OrientedBox& b, const View& v, const cv::Scalar& fill,
         const cv::Scalar& edge);
void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& c,
          bool backdrop);
std::string fmt(double v, int prec);
double nice(double x);
void scale_bar_and_north(cv::Mat& img, const View& v);
void draw_road(cv::Mat& img, const RoadGeometry& road, const View& v);

}  // namespace sim::draw
