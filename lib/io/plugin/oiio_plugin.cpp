// silclip — the OpenImageIO plugin: the only code that links OpenImageIO.
//
// Debian's libOpenImageIO pulls in about 260 shared libraries (codecs, GDAL, DICOM, ...) whose
// loading costs ~0.4 s at every process start. Linked into the executable, every `silclip info`
// would pay it; loaded with dlopen by io/image_io.cpp on the first image read or write, only
// the commands that touch images do. Plain C ABI so that nothing C++ crosses the boundary.
#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace {

void set_error(char* err, int errlen, std::string s) {
  for (char& ch : s)
    if (ch == '\n' || ch == '\r') ch = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  if (err && errlen > 0) {
    std::strncpy(err, s.c_str(), static_cast<std::size_t>(errlen - 1));
    err[errlen - 1] = '\0';
  }
}

}  // namespace

extern "C" {

// 1 when OpenImageIO has a writer for the file name's extension.
int silclip_oiio_can_write(const char* path) {
  auto probe = OIIO::ImageOutput::create(path);
  if (!probe) (void)OIIO::geterror();
  return probe ? 1 : 0;
}

// Writes w x h pixels of 4 channels (RGBA8, rows top first) to path; formats without alpha get
// RGB (the 4-byte stride skips alpha without a copy). Returns 1, or 0 with a message in err.
int silclip_oiio_write_rgba8(const char* path, int w, int h, const unsigned char* rgba, char* err, int errlen) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return set_error(err, errlen, OIIO::geterror()), 0;
  const bool alpha = out->supports("alpha");
  OIIO::ImageSpec spec(w, h, alpha ? 4 : 3, OIIO::TypeDesc::UINT8);
  if (alpha) {
    spec.alpha_channel = 3;
    // The caller's pixels are straight (unassociated) alpha: written as given, not divided.
    spec.attribute("oiio:UnassociatedAlpha", 1);
  }
  if (!out->open(path, spec)) return set_error(err, errlen, out->geterror()), 0;
  const OIIO::stride_t xstride = 4, ystride = static_cast<OIIO::stride_t>(4) * w;
  if (!out->write_image(OIIO::TypeDesc::UINT8, rgba, xstride, ystride)) {
    set_error(err, errlen, out->geterror());
    out->close();
    return 0;
  }
  if (!out->close()) return set_error(err, errlen, out->geterror()), 0;
  return 1;
}

// Reads an image as 8-bit RGBA (grey and RGB expanded, alpha 255 when absent). *pixels is
// malloc'd; free it with silclip_oiio_free. The size comes from the file's header (the spec),
// before any pixel is read: an image of more than max_pixels pixels returns -1 with *w and *h
// set and nothing allocated. Returns 1, or 0 with a message in err.
int silclip_oiio_read_rgba8_limited(const char* path, long long max_pixels, int* w, int* h, int* file_channels,
                                    unsigned char** pixels, char* err, int errlen) {
  // Straight alpha in, straight alpha out: no premultiplication on the way.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) return set_error(err, errlen, OIIO::geterror()), 0;
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.nchannels > 64 || spec.depth > 1)
    return set_error(err, errlen, "unsupported image size"), 0;
  if (static_cast<long long>(spec.width) * spec.height > max_pixels) {
    *w = spec.width;
    *h = spec.height;
    return -1;
  }
  const int nc = spec.nchannels;
  const std::size_t n = static_cast<std::size_t>(spec.width) * spec.height;
  unsigned char* src = static_cast<unsigned char*>(std::malloc(n * nc));
  unsigned char* dst = static_cast<unsigned char*>(std::malloc(n * 4));
  if (!src || !dst) {
    std::free(src);
    std::free(dst);
    return set_error(err, errlen, "out of memory"), 0;
  }
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT8, src)) {
    set_error(err, errlen, in->geterror());
    std::free(src);
    std::free(dst);
    return 0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char* s = src + i * nc;
    unsigned char* d = dst + 4 * i;
    if (nc >= 3) { d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; }
    else { d[0] = d[1] = d[2] = s[0]; }
    d[3] = nc == 4 ? s[3] : nc == 2 ? s[1] : 255;
  }
  std::free(src);
  *w = spec.width;
  *h = spec.height;
  *file_channels = nc;
  *pixels = dst;
  return 1;
}

void silclip_oiio_free(void* p) { std::free(p); }

}  // extern "C"
