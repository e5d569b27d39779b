#pragma once
// A plot canvas for the book's figures: panels with axes, numbered ticks,
// labels and titles; lines, curves, step histograms, bars, points, bands,
// legends and images; anti-aliased, with text set in DejaVu Sans.
//
// Coordinates: a Canvas is measured in pixels, origin top left, y down.
// A Plot maps data coordinates (x right, y up) into a rectangle of the canvas.
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "image.h"

namespace mc {

// The figure palette (sRGB, colour-blind safe, after Okabe and Ito).
namespace palette {
inline const Color black = srgb8(0, 0, 0);
inline const Color white = srgb8(255, 255, 255);
inline const Color grey = srgb8(120, 120, 120);
inline const Color light_grey = srgb8(215, 215, 215);
inline const Color blue = srgb8(0, 114, 178);
inline const Color orange = srgb8(230, 159, 0);
inline const Color green = srgb8(0, 158, 115);
inline const Color vermillion = srgb8(213, 94, 0);
inline const Color sky = srgb8(86, 180, 233);
inline const Color purple = srgb8(204, 121, 167);
inline const Color yellow = srgb8(240, 228, 66);
}  // namespace palette

struct Box {  // a rectangle in canvas pixels
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
};

enum class Align { left, center, right };

class Canvas {
public:
    Canvas(int width, int height, Color background = palette::white);

    int width() const { return image_.width; }
    int height() const { return image_.height; }
    const Image& image() const { return image_; }

    // Drawing primitives, all anti-aliased; alpha blends over what is there.
    void fill_box(const Box& box, Color color, float alpha = 1.0f);
    void stroke_box(const Box& box, Color color, double width = 1.0);
    void line(double x0, double y0, double x1, double y1, Color color, double width = 1.5, float alpha = 1.0f);
    void polyline(std::span<const double> xs, std::span<const double> ys, Color color, double width = 1.5,
                  bool dashed = false);
    void fill_polygon(std::span<const double> xs, std::span<const double> ys, Color color, float alpha = 1.0f);
    void disk(double cx, double cy, double radius, Color color, float alpha = 1.0f);
    void circle(double cx, double cy, double radius, Color color, double width = 1.0);

    // Text in DejaVu Sans (UTF-8, so Greek letters and symbols work). `size`
    // is the pixel height of the font; (x, y) is the baseline point that
    // `align` refers to. Returns the width of the text in pixels.
    double text(double x, double y, std::string_view utf8, double size, Color color = palette::black,
                Align align = Align::left);
    double text_width(std::string_view utf8, double size) const;
    // Text turned 90 degrees anticlockwise (for y-axis labels), centred on (x, y).
    void text_vertical(double x, double y, std::string_view utf8, double size, Color color = palette::black);

    // Copies an image in, top-left corner at (x, y), scaled by an integer factor.
    void blit(const Image& picture, int x, int y, int scale = 1);

private:
    Image image_;
};

struct Axis {
    double lo = 0, hi = 1;
    std::string label;
    bool log = false;            // base-10 logarithmic
    std::vector<double> ticks;   // empty: chosen automatically (1, 2, 5 steps)
};

struct Style {
    Color color = palette::blue;
    double width = 2.0;         // line width in pixels, or point radius
    std::string label;          // shown in the legend when not empty
    bool dashed = false;
    float alpha = 1.0f;
};

enum class Corner { top_left, top_right, bottom_left, bottom_right };

class Plot {
public:
    // A panel occupying `frame` of the canvas; the axes are inset to leave
    // room for tick numbers, labels and the title.
    Plot(Canvas& canvas, Box frame, Axis x, Axis y, std::string title = {});

    // Data coordinates to canvas pixels.
    double px(double x) const;
    double py(double y) const;
    Box plot_area() const;

    void line(std::span<const double> xs, std::span<const double> ys, const Style& style);
    void function(const std::function<double(double)>& f, const Style& style, double from, double to,
                  int segments = 400);
    // A step outline over bins [edges[i], edges[i+1]) with heights values[i].
    void step_histogram(std::span<const double> edges, std::span<const double> values, const Style& style);
    // Filled bars of the given width centred on xs.
    void bars(std::span<const double> xs, std::span<const double> heights, double bar_width, const Style& style);
    void points(std::span<const double> xs, std::span<const double> ys, const Style& style);
    // A filled band between lo(x) and hi(x).
    void band(std::span<const double> xs, std::span<const double> lo, std::span<const double> hi,
              const Style& style);
    void vline(double x, const Style& style);
    void hline(double y, const Style& style);
    // An arrow from (x0,y0) to (x1,y1) in data coordinates (a point mass, a pointer).
    void arrow(double x0, double y0, double x1, double y1, const Style& style);
    void text(double x, double y, std::string_view utf8, double size = 14, Color color = palette::black,
              Align align = Align::left);
    // An image stretched over the data rectangle [x0,x1] x [y0,y1].
    void image(const Image& picture, double x0, double y0, double x1, double y1);

    // Draws the frame, ticks, numbers, axis labels, title and the legend of
    // every labelled style, on top of the data. Call once, last.
    void finish(Corner legend = Corner::top_right);

private:
    Canvas& canvas_;
    Box frame_, area_;
    Axis x_, y_;
    std::string title_;
    struct LegendEntry {
        Style style;
        bool filled;
    };
    std::vector<LegendEntry> legend_;
};

// A horizontal colour bar for a colour map, with numbered ticks.
void colorbar(Canvas& canvas, Box box, const std::function<Color(double)>& map, double lo, double hi,
              std::string_view label);

// A perceptually ordered colour map from dark to bright (t in [0,1]).
Color colormap_inferno(double t);

}  // namespace mc
