#include "metrics/detection_rows.h"

namespace footfall {
namespace {

template <class T>
void Gather(const std::vector<std::size_t>& order, RowVector<T>* column) {
  if (column->empty()) return;
  RowVector<T> sorted;
  sorted.reserve(order.size());
  for (std::size_t k : order) sorted.push_back((*column)[k]);
  column->swap(sorted);
}

}  // namespace

Detection DetectionRows::operator[](std::size_t k) const {
  Detection d;
  d.frame = frame[k];
  d.id = id[k];
  d.line = line[k];
  if (!t_s.empty()) d.t_s = t_s[k];
  if (!x_m.empty()) d.x_m = x_m[k];
  if (!y_m.empty()) d.y_m = y_m[k];
  if (!box.empty()) d.box = box[k];
  if (!class_id.empty()) d.class_id = class_id[k];
  if (!confidence.empty()) d.confidence = confidence[k];
  if (!in_roi.empty()) d.in_roi = in_roi[k];
  if (!returns.empty()) d.returns = returns[k];
  if (!pixels.empty()) d.pixels = pixels[k];
  if (!visibility.empty()) d.visibility = visibility[k];
  return d;
}

void DetectionRows::Reserve(std::size_t rows, const Columns& columns) {
  frame.reserve(rows);
  id.reserve(rows);
  line.reserve(rows);
  if (columns.t_s) t_s.reserve(rows);
  if (columns.world) x_m.reserve(rows);
  if (columns.world) y_m.reserve(rows);
  if (columns.box) box.reserve(rows);
  if (columns.class_id) class_id.reserve(rows);
  if (columns.confidence) confidence.reserve(rows);
  if (columns.in_roi) in_roi.reserve(rows);
  if (columns.returns) returns.reserve(rows);
  if (columns.pixels) pixels.reserve(rows);
  if (columns.visibility) visibility.reserve(rows);
}

void DetectionRows::Append(const Detection& d, const Columns& columns) {
  frame.push_back(d.frame);
  id.push_back(d.id);
  line.push_back(d.line);
  if (columns.t_s) t_s.push_back(d.t_s);
  if (columns.world) x_m.push_back(d.x_m);
  if (columns.world) y_m.push_back(d.y_m);
  if (columns.box) box.push_back(d.box);
  if (columns.class_id) class_id.push_back(d.class_id);
  if (columns.confidence) confidence.push_back(d.confidence);
  if (columns.in_roi) in_roi.push_back(static_cast<std::int8_t>(d.in_roi));
  if (columns.returns) returns.push_back(d.returns);
  if (columns.pixels) pixels.push_back(d.pixels);
  if (columns.visibility) visibility.push_back(d.visibility);
}

void DetectionRows::Permute(const std::vector<std::size_t>& order) {
  Gather(order, &frame);
  Gather(order, &id);
  Gather(order, &line);
  Gather(order, &t_s);
  Gather(order, &x_m);
  Gather(order, &y_m);
  Gather(order, &box);
  Gather(order, &class_id);
  Gather(order, &confidence);
  Gather(order, &in_roi);
  Gather(order, &returns);
  Gather(order, &pixels);
  Gather(order, &visibility);
}

}  // namespace footfall
