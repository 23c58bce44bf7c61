// Image files in and out: OpenCV's imgcodecs, loaded on first use. The codecs (libpng, libjpeg,
// libtiff, GDAL, GDCM, OpenEXR: some 120 shared libraries) cost 0.13 s to load, more than a
// command that reads no image takes in all; so they live in a module of their own,
// libthrowcam_image_codecs.so, which the first image read or written opens (dlopen).
// It is one of throwcam's private files (studies/private_files.h).
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace throwcam {

// cv::imread(path, flags): the empty Mat when the file cannot be decoded, with the decoder's
// message in `error` if it gave one. Error when the module cannot be loaded.
cv::Mat DecodeImageFile(const std::string& path, int flags, std::string* error = nullptr);
// cv::imwrite(path, image): false when it cannot be written.
bool EncodeImageFile(const std::string& path, const cv::Mat& image);
// Where the module was loaded from (it loads it, Error when it cannot); for tests.
std::string ImageCodecsModulePath();

}  // namespace throwcam
