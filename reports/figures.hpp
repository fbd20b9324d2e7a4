#pragma once
// Figures a case hands the report beside its metrics: line plots (drawn as inline SVG in
// index.html) and small tables. Pure data; results.json carries them under "plots" and "tables".
#include <string>
#include <utility>
#include <vector>

namespace glassay::reports {

struct Series {
    std::string name;
    std::vector<std::pair<double, double>> points;  // (x, y), drawn in the order given
};

struct Plot {
    std::string title;
    std::string x_label, y_label;
    std::vector<Series> series;
    // The y values are durations: they vary from run to run like `timing` does, and comparisons
    // of runs leave the plot out (the rule isTimeMetric gives metrics).
    bool times = false;
};

struct Table {
    std::string title;
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;  // each row as wide as columns
};

}  // namespace glassay::reports
