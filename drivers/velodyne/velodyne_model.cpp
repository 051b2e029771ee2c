#include "drivers/velodyne/velodyne_model.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

namespace lrodom::drivers::velodyne {
namespace {

using core::LidarModel;

// VLP-16 and Puck Hi-Res: 16 lasers fired every 2.304 us, the sequence repeated every 55.296 us,
// two sequences per block (VLP-16 manual, "Precision azimuth calculation").
constexpr std::uint32_t kVlp16LaserNs = 2'304;
constexpr std::uint32_t kVlp16SequenceNs = 55'296;
// HDL-32E: 32 lasers fired 1.152 us apart, one block every 46.08 us (HDL-32E manual).
constexpr std::uint32_t kHdl32LaserNs = 1'152;
constexpr std::uint32_t kHdl32BlockNs = 46'080;
// VLP-32C: 32 lasers fired in 16 simultaneous pairs 2.304 us apart, one sequence (block) every
// 55.296 us (VLP-32C manual, firing timing table).
constexpr std::uint32_t kVlp32PairNs = 2'304;
constexpr std::uint32_t kVlp32BlockNs = 55'296;

// Fills the fields derived from the elevation and azimuth-offset tables.
ModelSpec with_derived_tables(ModelSpec s) {
  constexpr double kDegToRad = std::numbers::pi / 180.0;
  std::array<std::uint8_t, 32> order{};
  std::iota(order.begin(), order.begin() + s.lasers, std::uint8_t{0});
  std::stable_sort(order.begin(), order.begin() + s.lasers, [&](std::uint8_t a, std::uint8_t b) {
    return s.elevation_deg[a] < s.elevation_deg[b];
  });
  for (std::uint8_t r = 0; r < s.lasers; ++r) s.ring_of_laser[order[r]] = r;
  for (std::size_t i = 0; i < 32; ++i) {
    const double el = s.elevation_deg[i] * kDegToRad;
    s.cos_elevation[i] = static_cast<float>(std::cos(el));
    s.sin_elevation[i] = static_cast<float>(std::sin(el));
    s.azimuth_offset_cdeg[i] =
        static_cast<std::int16_t>(std::lround(s.azimuth_offset_deg[i] * 100.0f));
    s.record_fraction[i] = static_cast<float>(s.record_time_ns[i]) /
                           static_cast<float>(s.block_duration_ns);
  }
  return s;
}

ModelSpec make_vlp16_class(LidarModel model, std::uint8_t product, std::array<float, 32> el) {
  ModelSpec s{};
  s.model = model;
  s.product_id = product;
  s.lasers = 16;
  s.distance_unit_m = 0.002f;
  s.block_duration_ns = 2 * kVlp16SequenceNs;
  s.elevation_deg = el;
  s.azimuth_offset_deg = {};
  for (std::size_t k = 0; k < 32; ++k) {
    s.record_time_ns[k] = static_cast<std::uint32_t>(k / 16) * kVlp16SequenceNs +
                          static_cast<std::uint32_t>(k % 16) * kVlp16LaserNs;
  }
  return with_derived_tables(s);
}

ModelSpec make_hdl32e() {
  ModelSpec s{};
  s.model = LidarModel::kHdl32e;
  s.product_id = kProductHdl32e;
  s.lasers = 32;
  s.distance_unit_m = 0.002f;
  s.block_duration_ns = kHdl32BlockNs;
  s.elevation_deg = {-30.67f, -9.33f, -29.33f, -8.00f, -28.00f, -6.67f, -26.67f, -5.33f,
                     -25.33f, -4.00f, -24.00f, -2.67f, -22.67f, -1.33f, -21.33f, 0.00f,
                     -20.00f, 1.33f,  -18.67f, 2.67f,  -17.33f, 4.00f,  -16.00f, 5.33f,
                     -14.67f, 6.67f,  -13.33f, 8.00f,  -12.00f, 9.33f,  -10.67f, 10.67f};
  s.azimuth_offset_deg = {};
  for (std::size_t k = 0; k < 32; ++k) {
    s.record_time_ns[k] = static_cast<std::uint32_t>(k) * kHdl32LaserNs;
  }
  return with_derived_tables(s);
}

ModelSpec make_vlp32c() {
  ModelSpec s{};
  s.model = LidarModel::kVlp32c;
  s.product_id = kProductVlp32c;
  s.lasers = 32;
  s.distance_unit_m = 0.004f;
  s.block_duration_ns = kVlp32BlockNs;
  s.elevation_deg = {-25.0f,   -1.0f,   -1.667f, -15.639f, -11.31f, 0.0f,    -0.667f, -8.843f,
                     -7.254f,  0.333f,  -0.333f, -6.148f,  -5.333f, 1.333f,  0.667f,  -4.0f,
                     -4.667f,  1.667f,  1.0f,    -3.667f,  -3.333f, 3.333f,  2.333f,  -2.667f,
                     -3.0f,    7.0f,    4.667f,  -2.333f,  -2.0f,   15.0f,   10.333f, -1.333f};
  s.azimuth_offset_deg = {1.4f,  -4.2f, 1.4f, -1.4f, 1.4f,  -1.4f, 4.2f, -1.4f,
                          1.4f,  -4.2f, 1.4f, -1.4f, 4.2f,  -1.4f, 4.2f, -1.4f,
                          1.4f,  -4.2f, 1.4f, -4.2f, 4.2f,  -1.4f, 1.4f, -1.4f,
                          1.4f,  -1.4f, 1.4f, -4.2f, 4.2f,  -1.4f, 1.4f, -1.4f};
  for (std::size_t k = 0; k < 32; ++k) {
    s.record_time_ns[k] = static_cast<std::uint32_t>(k / 2) * kVlp32PairNs;
  }
  return with_derived_tables(s);
}

const ModelSpec kVlp16 = make_vlp16_class(
    LidarModel::kVlp16, kProductVlp16,
    {-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15});
const ModelSpec kPuckHiRes = make_vlp16_class(
    LidarModel::kPuckHiRes, kProductPuckHiRes,
    {-10.0f, 0.667f, -8.667f, 2.0f, -7.333f, 3.333f, -6.0f, 4.667f, -4.667f, 6.0f, -3.333f,
     7.333f, -2.0f, 8.667f, -0.667f, 10.0f});
const ModelSpec kHdl32e = make_hdl32e();
const ModelSpec kVlp32c = make_vlp32c();

}  // namespace

const ModelSpec* find_model_spec(LidarModel model) noexcept {
  switch (model) {
    case LidarModel::kVlp16: return &kVlp16;
    case LidarModel::kPuckHiRes: return &kPuckHiRes;
    case LidarModel::kHdl32e: return &kHdl32e;
    case LidarModel::kVlp32c: return &kVlp32c;
    case LidarModel::kUnknown: break;
  }
  return nullptr;
}

LidarModel model_from_product_id(std::uint8_t product_id) noexcept {
  for (LidarModel m : kSupportedModels) {
    if (find_model_spec(m)->product_id == product_id) return m;
  }
  return LidarModel::kUnknown;
}

std::optional<LidarModel> parse_model_name(std::string_view name) {
  std::string key;
  for (char c : name) {
    if (c == '-' || c == '_') continue;
    key.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  if (key == "vlp16") return LidarModel::kVlp16;
  if (key == "puckhires" || key == "vlp16hires") return LidarModel::kPuckHiRes;
  if (key == "hdl32e" || key == "hdl32") return LidarModel::kHdl32e;
  if (key == "vlp32c") return LidarModel::kVlp32c;
  return std::nullopt;
}

}  // namespace lrodom::drivers::velodyne
