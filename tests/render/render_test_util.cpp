#include "render_test_util.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

#include <filesystem>
#include <fstream>
#include <sstream>

namespace teletwin::render::test {

VideoProbe ProbeVideo(const std::string& path) {
  VideoProbe probe;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return probe;
  if (avformat_find_stream_info(fmt, nullptr) < 0) {
    avformat_close_input(&fmt);
    return probe;
  }
  const int index = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) {
    avformat_close_input(&fmt);
    return probe;
  }
  probe.opened = true;
  AVStream* st = fmt->streams[index];
  probe.codec = avcodec_get_name(st->codecpar->codec_id);
  probe.width = st->codecpar->width;
  probe.height = st->codecpar->height;
  probe.fps_num = st->avg_frame_rate.num;
  probe.fps_den = st->avg_frame_rate.den;
  const char* pf = av_get_pix_fmt_name(static_cast<AVPixelFormat>(st->codecpar->format));
  probe.pix_fmt = pf ? pf : "";

  // decode everything to count the frames the file really holds
  const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, st->codecpar);
  avcodec_open2(dec, codec, nullptr);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto drain = [&] {
    while (avcodec_receive_frame(dec, frame) == 0) ++probe.decoded;
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == index) {
      ++probe.packets;
      const int64_t pts = av_rescale_q(pkt->pts, st->time_base, av_inv_q(st->avg_frame_rate));
      probe.last_pts = std::max(probe.last_pts, pts);
      avcodec_send_packet(dec, pkt);
      drain();
    }
    av_packet_unref(pkt);
  }
  avcodec_send_packet(dec, nullptr);
  drain();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  avformat_close_input(&fmt);
  return probe;
}

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string TestOutputDir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(TELETWIN_TEST_BINARY_DIR) / "render_out" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

}  // namespace teletwin::render::test
