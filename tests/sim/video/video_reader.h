// Decodes a video back with libavformat and libavcodec, for the video tests.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/render/rgb_image.h"

namespace corridor::sim::video::testing {

struct DecodedVideo {
  std::string codec;
  double duration_s = 0.0;  ///< the container's
  double fps = 0.0;         ///< the stream's average frame rate
  std::vector<render::RgbImage> frames;
};

inline DecodedVideo decodeVideo(const std::string& path) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0)
    throw std::runtime_error("cannot open " + path);
  avformat_find_stream_info(format, nullptr);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  AVStream* stream = format->streams[index];
  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  AVCodecContext* codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(codec, stream->codecpar);
  avcodec_open2(codec, decoder, nullptr);
  DecodedVideo video;
  video.codec = decoder->name;
  video.duration_s = static_cast<double>(format->duration) / AV_TIME_BASE;
  video.fps = av_q2d(stream->avg_frame_rate);
  const int w = codec->width, h = codec->height;
  SwsContext* scaler = sws_getContext(w, h, codec->pix_fmt, w, h, AV_PIX_FMT_RGB24,
                                      SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  const auto receive = [&] {
    while (avcodec_receive_frame(codec, frame) == 0) {
      render::RgbImage image(w, h);
      std::uint8_t* out[] = {image.data().data()};
      const int stride[] = {3 * w};
      sws_scale(scaler, frame->data, frame->linesize, 0, h, out, stride);
      video.frames.push_back(std::move(image));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) {
      // A decoder with its output full takes no packet (EAGAIN) until its frames are read.
      while (avcodec_send_packet(codec, packet) == AVERROR(EAGAIN)) receive();
    }
    av_packet_unref(packet);
    receive();
  }
  avcodec_send_packet(codec, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&packet);
  sws_freeContext(scaler);
  avcodec_free_context(&codec);
  avformat_close_input(&format);
  return video;
}

/// Peak signal-to-noise ratio of `b` against `a` over every sample, in dB (infinity if equal).
inline double psnrDb(const render::RgbImage& a, const render::RgbImage& b) {
  double squared = 0.0;
  for (std::size_t i = 0; i < a.data().size(); ++i) {
    const double d = static_cast<double>(a.data()[i]) - b.data()[i];
    squared += d * d;
  }
  const double mse = squared / static_cast<double>(a.data().size());
  return mse == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace corridor::sim::video::testing
