// libthrowcam_image_codecs.so: OpenCV's imread and imwrite behind a C interface, opened on
// first use by studies/image_codecs.cc. The Mats cross by pointer: both sides share one
// libopencv_core. A decoder's exception does not cross; its message does.
#include <cstring>
#include <opencv2/imgcodecs.hpp>

extern "C" {

__attribute__((visibility("default"))) int throwcam_image_decode(const char* path, int flags,
                                                                 cv::Mat* out, char* error,
                                                                 size_t error_size) {
  try {
    *out = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    out->release();
    if (error_size > 0) {
      std::strncpy(error, e.err.c_str(), error_size - 1);
      error[error_size - 1] = '\0';
    }
  }
  return out->empty() ? 0 : 1;
}

__attribute__((visibility("default"))) int throwcam_image_encode(const char* path,
                                                                 const cv::Mat* image) {
  try {
    return cv::imwrite(path, *image) ? 1 : 0;
  } catch (const cv::Exception&) {
    return 0;
  }
}

}  // extern "C"
