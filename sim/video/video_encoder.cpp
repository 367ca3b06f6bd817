#include "sim/video/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstdio>
#include <stdexcept>

#include "sim/io/io_error.h"

namespace corridor::sim::video {

namespace {

std::string averror(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof(text));
  return text;
}

// FFmpeg's code of a system error is AVERROR(errno), minus the errno; its own codes are large
// tags and have none.
int errnoOf(int code) {
  constexpr int kLargestErrno = 4095;
  return code < 0 && -code <= kLargestErrno ? -code : 0;
}

// H.264 where Debian's libavcodec links libx264, else the MPEG-4 encoder every build has.
// FFmpeg and x264 report their statistics at every close; errors are thrown here instead.
void quietFfmpeg() {
  static const bool quiet = [] {
    av_log_set_level(AV_LOG_ERROR);
    return true;
  }();
  (void)quiet;
}

const AVCodec* chooseEncoder() {
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  return h264 != nullptr ? h264 : avcodec_find_encoder(AV_CODEC_ID_MPEG4);
}

}  // namespace

struct VideoEncoder::Impl {
  std::string path;
  std::string partial_path;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int width = 0;
  int height = 0;
  int frames = 0;
  bool finished = false;

  ~Impl() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(scaler);
    avcodec_free_context(&codec);
    if (format != nullptr && format->pb != nullptr) avio_closep(&format->pb);
    avformat_free_context(format);
    if (!finished) std::remove(partial_path.c_str());
  }

  void check(int code, const char* what) const {
    if (code < 0) throw std::runtime_error(path + ": " + what + ": " + averror(code));
  }

  // A failed call that wrote the file: an io::IoError with the system's reason.
  void checkWrite(int code, const char* what) const {
    if (code < 0) throw io::IoError(path, what, errnoOf(code), averror(code));
  }

  void openCodec(int fps) {
    const AVCodec* encoder = chooseEncoder();
    if (encoder == nullptr) throw std::runtime_error(path + ": no H.264 or MPEG-4 encoder");
    codec = avcodec_alloc_context3(encoder);
    codec->width = width;
    codec->height = height;
    codec->time_base = {1, fps};
    codec->framerate = {fps, 1};
    codec->pix_fmt = AV_PIX_FMT_YUV420P;
    codec->gop_size = fps;
    codec->max_b_frames = 0;
    codec->thread_count = 1;
    if (encoder->id == AV_CODEC_ID_H264) {
      // Constant quality: CRF 18 is visually lossless for x264 (its documentation's guide).
      av_opt_set(codec->priv_data, "preset", "veryfast", 0);
      av_opt_set(codec->priv_data, "crf", "18", 0);
    } else {
      codec->flags |= AV_CODEC_FLAG_QSCALE;
      codec->global_quality = FF_QP2LAMBDA * 3;  // fixed quantiser 3 of 1..31: near lossless
    }
    if ((format->oformat->flags & AVFMT_GLOBALHEADER) != 0)
      codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    check(avcodec_open2(codec, encoder, nullptr), "cannot open the encoder");
    check(avcodec_parameters_from_context(stream->codecpar, codec), "encoder parameters");
    stream->time_base = codec->time_base;
  }

  // Writes every packet the encoder has ready.
  void drain() {
    while (true) {
      const int got = avcodec_receive_packet(codec, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, "cannot encode");
      // Each frame shows for one period: without a duration the MP4's edit list would end at
      // the last frame's start and drop it.
      packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      checkWrite(av_interleaved_write_frame(format, packet), "cannot write");
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, int fps)
    : impl_(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0)
    throw std::invalid_argument("a video's width and height must be positive and even");
  if (fps < 1 || fps > 120) throw std::invalid_argument("a video's rate must be 1 to 120 fps");
  quietFfmpeg();
  Impl& v = *impl_;
  v.path = path;
  v.partial_path = path + ".partial";
  v.width = width;
  v.height = height;
  v.check(avformat_alloc_output_context2(&v.format, nullptr, "mp4", v.partial_path.c_str()),
          "cannot make an MP4");
  v.stream = avformat_new_stream(v.format, nullptr);
  if (v.stream == nullptr) throw std::runtime_error(path + ": cannot add a video stream");
  v.openCodec(fps);
  v.checkWrite(avio_open(&v.format->pb, v.partial_path.c_str(), AVIO_FLAG_WRITE),
               "cannot create");
  v.checkWrite(avformat_write_header(v.format, nullptr), "cannot write the header");
  v.scaler = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                            SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
  v.frame = av_frame_alloc();
  v.packet = av_packet_alloc();
  if (v.scaler == nullptr || v.frame == nullptr || v.packet == nullptr)
    throw std::runtime_error(path + ": out of memory");
  v.frame->format = AV_PIX_FMT_YUV420P;
  v.frame->width = width;
  v.frame->height = height;
  v.check(av_frame_get_buffer(v.frame, 0), "cannot allocate a frame");
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::addFrame(const render::RgbImage& image) {
  Impl& v = *impl_;
  if (image.width() != v.width || image.height() != v.height)
    throw std::invalid_argument(v.path + ": a frame of another size than the video's");
  v.check(av_frame_make_writable(v.frame), "cannot reuse the frame");
  const std::uint8_t* source[] = {image.data().data()};
  const int stride[] = {3 * v.width};
  sws_scale(v.scaler, source, stride, 0, v.height, v.frame->data, v.frame->linesize);
  v.frame->pts = v.frames++;
  v.check(avcodec_send_frame(v.codec, v.frame), "cannot encode");
  v.drain();
}

void VideoEncoder::finish() {
  Impl& v = *impl_;
  v.check(avcodec_send_frame(v.codec, nullptr), "cannot flush the encoder");
  v.drain();
  v.checkWrite(av_write_trailer(v.format), "cannot write the index");
  v.checkWrite(avio_closep(&v.format->pb), "cannot close");
  if (std::rename(v.partial_path.c_str(), v.path.c_str()) != 0)
    throw io::IoError::fromErrno(v.path, "cannot move the finished video into place");
  v.finished = true;
}

std::string VideoEncoder::codecName() const { return impl_->codec->codec->name; }

int VideoEncoder::frames() const { return impl_->frames; }

}  // namespace corridor::sim::video
