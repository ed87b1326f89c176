// Exact nearest-neighbour search for a metric bounded below by the plane's (docs/planning.md,
// "Planners"): d(a, b) ≥ ‖P(a) − P(b)‖ for a map P of the elements into the disc ‖P‖ ≤ R — the task
// plane's length metric, with P the end-effector point (x, y): within half a turn d is that chord,
// beyond it ρ_a + ρ_b ≥ ‖P(a) − P(b)‖. Each element is kept with P and its two coordinates c (the
// task plane's (ψ, ρ)), from which d is computed without touching the element, in square cells of
// side h over the disc's box by P; a query examines only the cells that can hold an answer and
// computes d only for the elements whose chord ‖P(a) − P(b)‖ does not already decide the answer (it
// rules an element out, or it is d itself — where the first coordinates differ by less than a span
// (the task plane: half a turn in ψ) — and inside the radius).
// Answers are those of a brute-force scan with d (ties in d broken by the cells' order, the same in
// every run), sorted by d as OMPL's GNAT sorts them; the distance function of NearestNeighbors is
// not used. For this family's .cc files only (it names OMPL types).
#pragma once

#include <ompl/datastructures/NearestNeighbors.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

namespace wsd {

template <typename T>
class PlaneGridNeighbors : public ompl::NearestNeighbors<T> {
 public:
  using Point = std::array<double, 2>;
  struct Place {
    Point point;        // P
    Point coordinates;  // c
  };
  using Locate = std::function<Place(const T&)>;
  using Measure = std::function<double(const Point&, const Point&)>;  // d from the coordinates

  // P and c, d, the span s (d is the chord where |c_b[0] − c_a[0]| < s), the disc radius R and the
  // cell side h (0 < h ≤ 2R). Where the elements crowd (a cell holding more than kCrowded), h
  // halves, down to min_cell (default h: never), and every element moves to its new cell, so that
  // a query examines few elements where the planner packs its tree (informed sampling) as where it
  // does not.
  PlaneGridNeighbors(Locate locate, Measure distance, double chord_span, double radius, double cell,
                     double min_cell = 0.0)
      : locate_(std::move(locate)),
        distance_(std::move(distance)),
        chord_span_(chord_span),
        radius_(radius),
        min_cell_(std::min(cell, min_cell > 0.0 ? min_cell : cell)) {
    Resize(cell);
  }
  double cell() const { return cell_; }

  bool reportsSortedResults() const override { return true; }
  void clear() override {
    for (std::vector<Entry>& entries : cells_) entries.clear();
    size_ = 0;
  }
  void add(const T& data) override {
    const Place place = locate_(data);
    std::vector<Entry>& entries = cells_[Cell(Index(place.point[0]), Index(place.point[1]))];
    entries.push_back({place, data});
    ++size_;
    if (entries.size() > kCrowded && 0.5 * cell_ >= min_cell_) Refine();
  }
  bool remove(const T& data) override {
    const Point p = locate_(data).point;
    std::vector<Entry>& entries = cells_[Cell(Index(p[0]), Index(p[1]))];
    for (size_t k = 0; k < entries.size(); ++k) {
      if (entries[k].data == data) {
        entries.erase(entries.begin() + k);  // keeps the cell's order, so answers do not depend on removals
        --size_;
        return true;
      }
    }
    return false;
  }
  T nearest(const T& data) const override {
    std::vector<T> found;
    nearestK(data, 1, found);
    return found.empty() ? T() : found.front();
  }
  // Rings of cells around the query's cell, outwards, until the k-th best distance is below what
  // the next ring can hold.
  void nearestK(const T& data, std::size_t k, std::vector<T>& found) const override {
    found.clear();
    if (k == 0 || size_ == 0) return;
    const Place place = locate_(data);
    const Point& q = place.point;
    const int ci = Index(q[0]), cj = Index(q[1]);
    std::vector<std::pair<double, T>> best;  // a max-heap on d of at most k elements
    const auto farther = [](const std::pair<double, T>& a, const std::pair<double, T>& b) { return a.first < b.first; };
    const auto visit = [&](int i, int j) {
      if (i < 0 || j < 0 || i >= side_ || j >= side_) return;
      for (const Entry& entry : cells_[Cell(i, j)]) {
        if (best.size() == k && SquaredChord(q, entry.place.point) > Squared(best.front().first + kSlack)) continue;
        const double d = distance_(place.coordinates, entry.place.coordinates);
        if (best.size() < k) {
          best.emplace_back(d, entry.data);
          std::push_heap(best.begin(), best.end(), farther);
        } else if (d < best.front().first) {
          std::pop_heap(best.begin(), best.end(), farther);
          best.back() = {d, entry.data};
          std::push_heap(best.begin(), best.end(), farther);
        }
      }
    };
    for (int ring = 0; ring < side_; ++ring) {
      // Every element of this ring and beyond is at least (ring − 1) h away in the plane.
      if (best.size() == k && best.front().first < (ring - 1) * cell_ - kSlack) break;
      if (ring == 0) {
        visit(ci, cj);
        continue;
      }
      for (int i = ci - ring; i <= ci + ring; ++i) {
        visit(i, cj - ring);
        visit(i, cj + ring);
      }
      for (int j = cj - ring + 1; j < cj + ring; ++j) {
        visit(ci - ring, j);
        visit(ci + ring, j);
      }
    }
    std::sort_heap(best.begin(), best.end(), farther);
    for (const auto& [d, element] : best) found.push_back(element);
  }
  // Every element with d ≤ radius.
  void nearestR(const T& data, double radius, std::vector<T>& found) const override {
    Within(data, radius, &found);
    const Point coordinates = locate_(data).coordinates;
    within_.clear();
    for (const T& element : found) within_.emplace_back(distance_(coordinates, locate_(element).coordinates), element);
    std::stable_sort(within_.begin(), within_.end(),
                     [](const std::pair<double, T>& a, const std::pair<double, T>& b) { return a.first < b.first; });
    found.clear();
    for (const auto& [d, element] : within_) found.push_back(element);
  }
  // The same unsorted (in the cells' order). A chord inside the radius by more than the slack, where
  // it is d, answers without d.
  void Within(const T& data, double radius, std::vector<T>* within) const {
    const Place place = locate_(data);
    const Point& q = place.point;
    within->clear();
    const double outer = Squared(radius + kSlack), inner = radius > kSlack ? Squared(radius - kSlack) : 0.0;
    const int i_low = Index(q[0] - radius), i_high = Index(q[0] + radius);
    const int j_low = Index(q[1] - radius), j_high = Index(q[1] + radius);
    for (int i = i_low; i <= i_high; ++i) {
      for (int j = j_low; j <= j_high; ++j) {
        for (const Entry& entry : cells_[Cell(i, j)]) {
          const double chord = SquaredChord(q, entry.place.point);
          if (chord > outer) continue;
          if ((chord < inner && std::abs(entry.place.coordinates[0] - place.coordinates[0]) < chord_span_) ||
              distance_(place.coordinates, entry.place.coordinates) <= radius)
            within->push_back(entry.data);
        }
      }
    }
  }
  std::size_t size() const override { return size_; }
  void list(std::vector<T>& data) const override {
    data.clear();
    for (const std::vector<Entry>& entries : cells_)
      for (const Entry& entry : entries) data.push_back(entry.data);
  }

 private:
  // Rounding of d and of the chord computed from P: far below any distance the planners use.
  static constexpr double kSlack = 1e-9;
  static constexpr std::size_t kCrowded = 32;
  struct Entry {
    Place place;
    T data;
  };
  static double Squared(double x) { return x * x; }
  static double SquaredChord(const Point& a, const Point& b) { return Squared(a[0] - b[0]) + Squared(a[1] - b[1]); }
  // Elements outside the disc's box go to its border cells, where they are farther from every
  // query than their cell says: the bounds above still hold.
  int Index(double coordinate) const {
    return std::clamp(static_cast<int>(std::floor((coordinate + radius_) / cell_)), 0, side_ - 1);
  }
  size_t Cell(int i, int j) const { return static_cast<size_t>(i) * side_ + j; }
  void Resize(double cell) {
    cell_ = cell;
    side_ = std::max(1, static_cast<int>(std::ceil(2.0 * radius_ / cell)));
    cells_.assign(static_cast<size_t>(side_) * side_, {});
  }
  // Halves h; the elements keep their order (cell by cell, then within a cell), so the answers of a
  // run do not depend on when this happened.
  void Refine() {
    std::vector<std::vector<Entry>> old;
    old.swap(cells_);
    Resize(0.5 * cell_);
    for (const std::vector<Entry>& entries : old)
      for (const Entry& entry : entries)
        cells_[Cell(Index(entry.place.point[0]), Index(entry.place.point[1]))].push_back(entry);
  }

  Locate locate_;
  Measure distance_;
  double chord_span_;
  double radius_, min_cell_, cell_ = 0.0;
  int side_ = 0;
  std::vector<std::vector<Entry>> cells_;
  std::size_t size_ = 0;
  mutable std::vector<std::pair<double, T>> within_;
};

}  // namespace wsd
