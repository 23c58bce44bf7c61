#include "imaging/plant_background.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/random.h"

namespace throwcam {
namespace {

cv::Scalar Bgr(double r, double g, double b) { return cv::Scalar(b, g, r); }

// The ball's hue at another brightness and saturation: clutter the detector must not take
// for the ball.
cv::Scalar SimilarHue(const std::array<int, 3>& rgb, double brightness, double desaturate) {
  const double grey = (rgb[0] + rgb[1] + rgb[2]) / 3.0;
  auto channel = [&](int c) {
    return std::clamp(brightness * (grey + (1.0 - desaturate) * (c - grey)), 0.0, 255.0);
  };
  return Bgr(channel(rgb[0]), channel(rgb[1]), channel(rgb[2]));
}

}  // namespace

cv::Mat GeneratePlantBackground(int width_px, int height_px, std::uint64_t seed,
                                const std::array<int, 3>& ball_rgb) {
  Rng rng(seed, 0x706c616e74ULL);  // "plant"
  const int w = width_px;
  const int h = height_px;
  cv::Mat image(h, w, CV_8UC3);
  const int floor_y = static_cast<int>(h * rng.Uniform(0.62, 0.8));
  // Wall: a vertical gradient; floor: darker, with a yellow safety line.
  for (int y = 0; y < h; ++y) {
    const double t = static_cast<double>(y) / h;
    const cv::Scalar c = y < floor_y ? Bgr(178 - 40 * t, 176 - 40 * t, 170 - 40 * t)
                                     : Bgr(96 + 20 * t, 98 + 20 * t, 100 + 20 * t);
    image.row(y).setTo(c);
  }
  const int line_y = floor_y + static_cast<int>((h - floor_y) * rng.Uniform(0.3, 0.6));
  cv::rectangle(image, cv::Rect(0, line_y, w, std::max(3, h / 60)), Bgr(214, 180, 30), cv::FILLED);

  // Racking: orange uprights, blue beams, boxes on the beams.
  const int bays = 2 + static_cast<int>(rng.Bits() % 3);
  const int upright_w = std::max(4, w / 90);
  for (int b = 0; b <= bays; ++b) {
    const int x = static_cast<int>((b + rng.Uniform(-0.1, 0.1)) * w / bays);
    cv::rectangle(image, cv::Rect(x - upright_w / 2, 0, upright_w, floor_y), Bgr(225, 110, 35),
                  cv::FILLED);
  }
  const int levels = 2 + static_cast<int>(rng.Bits() % 2);
  for (int l = 1; l <= levels; ++l) {
    const int y = floor_y * l / (levels + 1);
    const int beam_h = std::max(4, h / 70);
    cv::rectangle(image, cv::Rect(0, y, w, beam_h), Bgr(40, 70, 160), cv::FILLED);
    int x = static_cast<int>(rng.Uniform(0, w / 10.0));
    while (x < w) {
      const int bw = static_cast<int>(rng.Uniform(0.05, 0.14) * w);
      const int bh = static_cast<int>(rng.Uniform(0.5, 0.9) * floor_y / (levels + 1));
      const double kind = rng.Uniform(0, 1);
      cv::Scalar colour = Bgr(rng.Uniform(150, 190), rng.Uniform(110, 140), rng.Uniform(70, 95));
      if (kind > 0.85)
        colour = SimilarHue(ball_rgb, rng.Uniform(0.55, 0.85), rng.Uniform(0.2, 0.5));
      if (kind < 0.12)
        colour = Bgr(rng.Uniform(40, 70), rng.Uniform(90, 130), rng.Uniform(160, 200));
      const cv::Rect box(x, y - bh, bw, bh);
      cv::rectangle(image, box, colour, cv::FILLED);
      cv::rectangle(image, box, colour * 0.7, std::max(1, w / 400));
      if (kind <= 0.85 && kind >= 0.12) {  // tape across a cardboard box
        cv::rectangle(image, cv::Rect(x, y - bh / 2 - 2, bw, 4), colour * 1.15, cv::FILLED);
      }
      x += bw + static_cast<int>(rng.Uniform(0.005, 0.04) * w);
    }
  }
  // A few loose parts bins on the floor, one of nearly the ball's hue.
  for (int i = 0; i < 3; ++i) {
    const int bw = static_cast<int>(rng.Uniform(0.06, 0.12) * w);
    const int bh = static_cast<int>(rng.Uniform(0.05, 0.1) * h);
    const int x = static_cast<int>(rng.Uniform(0, w - bw));
    const int y = std::min(h - bh, floor_y + static_cast<int>(rng.Uniform(0, 0.5) * (h - floor_y)));
    const cv::Scalar colour =
        i == 0 ? SimilarHue(ball_rgb, 0.9, 0.1)
               : Bgr(rng.Uniform(50, 90), rng.Uniform(60, 100), rng.Uniform(60, 110));
    cv::rectangle(image, cv::Rect(x, y, bw, bh), colour, cv::FILLED);
  }
  // Texture: fixed low-amplitude noise, slightly blurred, as concrete and cardboard have.
  cv::Mat texture(h, w, CV_16SC3);
  for (int y = 0; y < h; ++y) {
    auto* row = texture.ptr<cv::Vec3s>(y);
    for (int x = 0; x < w; ++x) {
      const auto v = static_cast<short>(std::lround(6.0 * rng.Normal()));
      row[x] = cv::Vec3s(v, v, v);
    }
  }
  cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.8);
  cv::Mat out;
  cv::add(image, texture, out, cv::noArray(), CV_8UC3);
  cv::GaussianBlur(out, out, cv::Size(3, 3), 0.6);  // the lens is not perfectly sharp
  return out;
}

}  // namespace throwcam
