#include "image_occupancy.hpp"

#include "actmap/errors.hpp"
#include "actmap/regular_file.hpp"
#include "image_header.hpp"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>

namespace actmap::grid::detail {

cv::Mat read_image(const std::string& path, std::int64_t max_pixels) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw MapError(path + ": no such map file");
    }
    if (std::filesystem::is_directory(path, ec)) {
        throw MapError(path + ": is a directory, not a map file");
    }
    refuse_special_file<MapError>(path, "map file");
    if (std::filesystem::file_size(path, ec) == 0) {
        throw MapError(path + ": empty file");
    }
    {
        std::ifstream probe(path, std::ios::binary);
        if (!probe) {
            throw MapError(path + ": cannot open map file for reading");
        }
    }
    // Refused by its header, before the decoder allocates its pixels.
    if (const auto size = image_header_size(path); size && max_pixels > 0) {
        if (size->width > 0 && size->height > 0 && size->width * size->height > max_pixels) {
            throw MapError(path + ": image of " + std::to_string(size->width) + " x " +
                           std::to_string(size->height) + " px is larger than the limit of " +
                           std::to_string(max_pixels) +
                           " pixels (raise it with max_pixels / --max-map-pixels or "
                           "ACTMAP_MAX_MAP_PIXELS)");
        }
    }
    cv::Mat image;
    try {
        image = cv::imread(path, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
        throw MapError(path + ": cannot decode image (" + e.what() + ")");
    }
    if (image.empty()) {
        throw MapError(path + ": cannot decode image (corrupt or unsupported image data)");
    }
    if (image.dims != 2 || image.rows == 0 || image.cols == 0) {
        throw MapError(path + ": empty image");
    }
    if (image.depth() != CV_8U && image.depth() != CV_16U) {
        throw MapError(path + ": unsupported pixel depth (expected 8 or 16 bit)");
    }
    if (image.channels() < 1 || image.channels() > 4) {
        throw MapError(path + ": unsupported channel count " + std::to_string(image.channels()));
    }
    return image;
}

namespace {

template <typename T>
void convert(const cv::Mat& image, const PixelRule& rule, double maxval,
             std::vector<std::uint8_t>& out) {
    const int channels = image.channels();
    // Grey is the mean of the colour channels; a 2- or 4-channel image carries alpha last.
    const bool has_alpha = channels == 2 || channels == 4;
    const int colour = has_alpha ? channels - 1 : channels;
    for (int r = 0; r < image.rows; ++r) {
        const T* px = image.ptr<T>(r);
        std::uint8_t* dst = out.data() + static_cast<std::size_t>(r) * image.cols;
        for (int c = 0; c < image.cols; ++c, px += channels) {
            double sum = 0.0;
            for (int k = 0; k < colour; ++k) {
                sum += px[k];
            }
            double grey = sum / colour;
            if (rule.negate) {
                grey = maxval - grey;
            }
            bool obstacle = false;
            if (rule.mode == PixelMode::raw) {
                obstacle = rule.unknown_is_obstacle
                               ? grey > rule.occupied_thresh * 100.0 || grey > 100.0
                               : grey > rule.occupied_thresh * 100.0 && grey <= 100.0;
            } else {
                const double p = (maxval - grey) / maxval;
                switch (rule.mode) {
                case PixelMode::threshold:
                    obstacle = p > rule.occupied_thresh;
                    break;
                case PixelMode::trinary:
                    obstacle = rule.unknown_is_obstacle ? !(p < rule.free_thresh)
                                                        : p > rule.occupied_thresh;
                    break;
                case PixelMode::scale: {
                    const bool opaque = !has_alpha || px[channels - 1] >= maxval;
                    obstacle = p > rule.occupied_thresh ||
                               (rule.unknown_is_obstacle && !(p < rule.free_thresh) && !opaque);
                    break;
                }
                case PixelMode::raw:
                    break;
                }
            }
            dst[c] = obstacle ? 1 : 0;
        }
    }
}

} // namespace

std::vector<std::uint8_t> image_occupancy(const cv::Mat& image, const PixelRule& rule) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(image.rows) * image.cols);
    if (image.depth() == CV_8U) {
        convert<std::uint8_t>(image, rule, 255.0, out);
    } else {
        convert<std::uint16_t>(image, rule, 65535.0, out);
    }
    return out;
}

} // namespace actmap::grid::detail
