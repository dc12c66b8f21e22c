#include <rc_fdem/contact/nbs_detector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#  include <immintrin.h>
#endif

namespace rc_fdem::contact
{
  void
  BoundingBoxes::resize(const std::size_t n_elements)
  {
    x_min.resize(n_elements);
    y_min.resize(n_elements);
    x_max.resize(n_elements);
    y_max.resize(n_elements);
  }



  void
  triangle_bounding_boxes(const std::vector<double> &vertex_x,
                          const std::vector<double> &vertex_y,
                          BoundingBoxes             &boxes)
  {
    if (vertex_x.size() != vertex_y.size() || vertex_x.size() % 3 != 0)
      throw std::invalid_argument("triangle_bounding_boxes: x and y must both hold 3 n "
                                  "vertex coordinates");
    const std::size_t n = vertex_x.size() / 3;
    boxes.resize(n);
    const double *x0 = vertex_x.data(), *x1 = x0 + n, *x2 = x1 + n;
    const double *y0 = vertex_y.data(), *y1 = y0 + n, *y2 = y1 + n;
    for (std::size_t e = 0; e < n; ++e)
      {
        boxes.x_min[e] = std::min(std::min(x0[e], x1[e]), x2[e]);
        boxes.x_max[e] = std::max(std::max(x0[e], x1[e]), x2[e]);
        boxes.y_min[e] = std::min(std::min(y0[e], y1[e]), y2[e]);
        boxes.y_max[e] = std::max(std::max(y0[e], y1[e]), y2[e]);
      }
  }



  namespace
  {
    /** Grows `v` to at least `n` entries filled with `value`; never shrinks it. */
    void
    grow_to(std::vector<unsigned int> &v, const std::size_t n, const unsigned int value)
    {
      if (v.size() < n)
        v.resize(n, value);
    }
  } // namespace



  void
  NbsDetector::prepare_grid(const BoundingBoxes &boxes, const double buffer)
  {
    const std::size_t n = boxes.size();
    if (boxes.y_min.size() != n || boxes.x_max.size() != n || boxes.y_max.size() != n)
      throw std::invalid_argument("NbsDetector::detect: the four box arrays differ in length");
    if (n >= none)
      throw std::invalid_argument("NbsDetector::detect: more than 2^32 - 2 elements");
    if (!(buffer >= 0.0) || !std::isfinite(buffer))
      throw std::invalid_argument("NbsDetector::detect: the buffer must be finite and >= 0");

    const double *x_min = boxes.x_min.data(), *y_min = boxes.y_min.data();
    const double *x_max = boxes.x_max.data(), *y_max = boxes.y_max.data();

    // One pass for the extent of the scene and the largest element.
    double lowest_x = x_min[0], lowest_y = y_min[0];
    double highest_x = x_max[0], highest_y = y_max[0];
    double largest_side = 0.0;
    bool   all_valid    = true;
    for (std::size_t e = 0; e < n; ++e)
      {
        const double width = x_max[e] - x_min[e], height = y_max[e] - y_min[e];
        // false for NaN, for an inverted box and for inf - inf
        all_valid &= (width >= 0.0) & (height >= 0.0);
        largest_side = std::max(largest_side, std::max(width, height));
        lowest_x     = std::min(lowest_x, x_min[e]);
        lowest_y     = std::min(lowest_y, y_min[e]);
        highest_x    = std::max(highest_x, x_max[e]);
        highest_y    = std::max(highest_y, y_max[e]);
      }
    const double extent = std::max(highest_x - lowest_x, highest_y - lowest_y);
    if (!all_valid || !std::isfinite(largest_side) || !std::isfinite(extent))
      throw std::invalid_argument("NbsDetector::detect: a box is not finite, has "
                                  "x_max < x_min or y_max < y_min, or the scene is wider "
                                  "than a double can span");

    // Two enlarged boxes that overlap have lower-left corners at most
    // largest_side + 2 buffer apart along each axis: with cells that large, they
    // fall in the same or adjacent cells. The small excess covers rounding in the
    // overlap test and in the mapping, so that not one pair at exact touch is lost.
    const double magnitude =
      std::max(std::max(std::abs(lowest_x), std::abs(highest_x)),
               std::max(std::abs(lowest_y), std::abs(highest_y))) + buffer;
    const double largest_enlarged = largest_side + 2.0 * buffer;
    double       cell = largest_enlarged * (1.0 + 1.0e-6) +
                  64.0 * std::numeric_limits<double>::epsilon() * magnitude;
    // A scene far wider than its elements: coarser cells keep the heads bounded.
    const double widest_grid = max_cells_per_axis - 2;
    if (extent > widest_grid * cell)
      cell = extent / widest_grid;
    if (!(cell > 0.0)) // every box a point, all at the origin
      cell = 1.0;

    origin_x_          = lowest_x;
    origin_y_          = lowest_y;
    cell_size_         = cell;
    inverse_cell_size_ = 1.0 / cell;
    // the same expression as the mapping, which is monotonic: every index is in range
    n_columns_ =
      static_cast<unsigned int>((highest_x - origin_x_) * inverse_cell_size_) + 1;
    n_rows_ = static_cast<unsigned int>((highest_y - origin_y_) * inverse_cell_size_) + 1;
  }



  void
  NbsDetector::EntryArrays::make_room(const std::size_t n)
  {
    if (element.size() < n + padding) // only while warming up
      {
        for (auto *v : {&x_min, &y_min, &x_max, &y_max})
          v->resize(n + padding);
        element.resize(n + padding);
      }
  }



  void
  NbsDetector::prepare_storage(const std::size_t n_elements)
  {
    // Blocks about as long as an average row, within [1, 256]: rows read in long
    // runs, and at most n + block_size * min(n, n_rows) <= 2 n entry slots.
    block_size_ = static_cast<unsigned int>(
      std::clamp<std::size_t>(n_elements / n_rows_, 1, 256));
    const std::size_t max_blocks =
      n_elements / block_size_ + std::min<std::size_t>(n_elements, n_rows_);
    if (entries_.size() < max_blocks * block_size_)
      {
        entries_.resize(max_blocks * block_size_);
        next_in_cell_.resize(max_blocks * block_size_);
      }
    if (next_block_.size() < max_blocks)
      next_block_.resize(max_blocks);
    n_blocks_used_ = 0;
    if (neighbourhoods_.size() < n_columns_)
      neighbourhoods_.resize(n_columns_);
    grow_to(newest_block_of_row_, n_rows_, none);
    grow_to(free_in_row_, n_rows_, 0);
    grow_to(head_of_column_, n_columns_ + 2, none);
    for (RowOfCells &cells : rows_of_cells_)
      {
        grow_to(cells.first_of_column, n_columns_ + 2, 0);
        grow_to(cells.count_of_column, n_columns_ + 2, 0);
        grow_to(cells.occupied_columns, n_columns_ + 1, 0); // + 1: see build_row_of_cells
        cells.entries.make_room(0); // the padding, read even for an empty row
      }
  }



  void
  NbsDetector::build_row_lists(const BoundingBoxes &boxes, const double buffer)
  {
    const double *x_min = boxes.x_min.data(), *y_min = boxes.y_min.data();
    const double *x_max = boxes.x_max.data(), *y_max = boxes.y_max.data();
    const unsigned int block_size = block_size_;
    const std::size_t  n          = boxes.size();
    for (std::size_t e = 0; e < n; ++e)
      {
        const unsigned int row =
          static_cast<unsigned int>((y_min[e] - origin_y_) * inverse_cell_size_);
        unsigned int block = newest_block_of_row_[row];
        unsigned int free  = free_in_row_[row];
        if (free == 0) // the row's newest block is full, or it has none yet
          {
            const unsigned int fresh = n_blocks_used_++;
            next_block_[fresh]        = block;
            newest_block_of_row_[row] = block = fresh;
            free                      = block_size;
          }
        free_in_row_[row] = free - 1;
        Entry &entry  = entries_[std::size_t(block) * block_size + (block_size - free)];
        entry.x_min   = x_min[e] - buffer;
        entry.y_min   = y_min[e] - buffer;
        entry.x_max   = x_max[e] + buffer;
        entry.y_max   = y_max[e] + buffer;
        entry.element = static_cast<unsigned int>(e);
        entry.column =
          static_cast<unsigned int>((x_min[e] - origin_x_) * inverse_cell_size_) + 1;
      }
  }



  void
  NbsDetector::build_row_of_cells(const unsigned int row, RowOfCells &cells)
  {
    // 1. Column lists: link the row's entries cell by cell.
    unsigned int *heads      = head_of_column_.data();
    unsigned int *occupied   = cells.occupied_columns.data();
    unsigned int  n_occupied = 0, n_entries = 0;
    unsigned int  block      = newest_block_of_row_[row];
    unsigned int  n_filled   = block_size_ - free_in_row_[row]; // older blocks are full
    for (; block != none; block = next_block_[block], n_filled = block_size_)
      {
        const std::size_t begin = std::size_t(block) * block_size_;
        for (std::size_t slot = begin; slot < begin + n_filled; ++slot)
          {
            const unsigned int column = entries_[slot].column;
            const unsigned int head   = heads[column];
            // written always, kept only for a newly occupied column: no mispredicted
            // branch, and the spare last slot of `occupied` takes the extra write
            occupied[n_occupied] = column;
            n_occupied += (head == none);
            next_in_cell_[slot] = head;
            heads[column]       = static_cast<unsigned int>(slot);
          }
        n_entries += n_filled;
      }
    newest_block_of_row_[row] = none;
    free_in_row_[row]         = 0;

    // 2. Copy the cells one after another into the row's arrays, for the tests.
    EntryArrays &arrays = cells.entries;
    arrays.make_room(n_entries);
    unsigned int position = 0;
    for (unsigned int k = 0; k < n_occupied; ++k)
      {
        const unsigned int column     = occupied[k];
        cells.first_of_column[column] = position;
        for (unsigned int slot = heads[column]; slot != none; slot = next_in_cell_[slot])
          {
            const Entry &entry       = entries_[slot];
            arrays.x_min[position]   = entry.x_min;
            arrays.y_min[position]   = entry.y_min;
            arrays.x_max[position]   = entry.x_max;
            arrays.y_max[position]   = entry.y_max;
            arrays.element[position] = entry.element;
            ++position;
          }
        cells.count_of_column[column] = position - cells.first_of_column[column];
        heads[column]                 = none;
      }
    cells.n_occupied = n_occupied;
    cells.n_entries  = n_entries;
    n_cells_used_ += n_occupied;
  }



  void
  NbsDetector::empty_row_of_cells(RowOfCells &cells) const
  {
    for (unsigned int k = 0; k < cells.n_occupied; ++k)
      cells.count_of_column[cells.occupied_columns[k]] = 0;
    cells.n_occupied = 0;
    cells.n_entries  = 0;
  }



  void
  NbsDetector::make_room_for_pairs(std::vector<CandidatePair> &pairs,
                                   const std::size_t           n_needed)
  {
    // Small steps: `pairs` is cut to length after each detection and grown again in
    // the next, and every step initialises its new slots. (When a step passes the
    // capacity, the vector itself doubles it, so the warm-up stays linear.)
    pairs.resize(std::max(n_needed,
                          pairs.size() + std::max<std::size_t>(4096, pairs.size() / 32)));
  }



  namespace
  {
    /** Slots past the last pair that the tests may write into. */
    constexpr unsigned int spare_pair_slots = 8;

    /**
     * Up to this many elements in a cell's half-neighbourhood, its tests are done
     * in place one by one; more, and they are gathered for the vector tests.
     */
    constexpr unsigned int few_to_test_in_place = 4;

    /** Read-only pointers into the arrays of entries, for the kernels below. */
    struct EntriesToRead
    {
      const double       *x_min, *y_min, *x_max, *y_max;
      const unsigned int *element;
    };

    /** Writable pointers into the arrays of entries. */
    struct EntriesToWrite
    {
      double       *x_min, *y_min, *x_max, *y_max;
      unsigned int *element;
    };

    template <typename Arrays>
    EntriesToRead
    to_read(const Arrays &a)
    {
      return {a.x_min.data(), a.y_min.data(), a.x_max.data(), a.y_max.data(),
              a.element.data()};
    }

    template <typename Arrays>
    EntriesToWrite
    to_write(Arrays &a)
    {
      return {a.x_min.data(), a.y_min.data(), a.x_max.data(), a.y_max.data(),
              a.element.data()};
    }

    /** Copies entries [first, first + count) of `from` to position `to` of `into`. */
    inline void
    copy_range(const EntriesToRead  &from,
               const unsigned int    first,
               const unsigned int    count,
               const EntriesToWrite &into,
               const unsigned int    to)
    {
#if defined(__AVX512F__) && defined(__AVX512VL__)
      // A cell seldom holds more than eight: one move of eight per array, no loop.
      // Whole vectors, not masked ones (slow on some processors): the arrays have
      // EntryArrays::padding spare entries, and what lands past `count` is
      // overwritten by the next range or never read.
      unsigned int m = 0;
      do
        {
          const unsigned int source = first + m, target = to + m;
          _mm512_storeu_pd(into.x_min + target, _mm512_loadu_pd(from.x_min + source));
          _mm512_storeu_pd(into.y_min + target, _mm512_loadu_pd(from.y_min + source));
          _mm512_storeu_pd(into.x_max + target, _mm512_loadu_pd(from.x_max + source));
          _mm512_storeu_pd(into.y_max + target, _mm512_loadu_pd(from.y_max + source));
          _mm256_storeu_si256(reinterpret_cast<__m256i *>(into.element + target),
                              _mm256_loadu_si256(
                                reinterpret_cast<const __m256i *>(from.element + source)));
          m += 8;
        }
      while (m < count);
#else
      for (unsigned int m = 0; m < count; ++m) // a few at a time: no memmove calls
        {
          into.x_min[to + m]   = from.x_min[first + m];
          into.y_min[to + m]   = from.y_min[first + m];
          into.x_max[to + m]   = from.x_max[first + m];
          into.y_max[to + m]   = from.y_max[first + m];
          into.element[to + m] = from.element[first + m];
        }
#endif
    }

    /** An element's enlarged box and index, tested against others one by one. */
    struct Probe
    {
      double       x_min, y_min, x_max, y_max;
      unsigned int element;

      Probe(const EntriesToRead &from, const unsigned int at)
        : x_min(from.x_min[at])
        , y_min(from.y_min[at])
        , x_max(from.x_max[at])
        , y_max(from.y_max[at])
        , element(from.element[at])
      {}
    };

    /**
     * Tests `probe` against entries [first, end) of `others`, one at a time, and
     * appends the overlapping pairs at found[n_found]. Whether two boxes overlap,
     * and which index is the smaller, are close to coin tosses in a dense scene, so
     * neither is a branch: every pair tested is written to the next free slot,
     * which advances only on overlap. Writes one slot past the last pair.
     */
    inline void
    test_one_by_one(const Probe         &probe,
                    const EntriesToRead &others,
                    const unsigned int   first,
                    const unsigned int   end,
                    CandidatePair       *found,
                    std::size_t         &n_found)
    {
      for (unsigned int m = first; m < end; ++m)
        {
          const bool overlap = (probe.x_min <= others.x_max[m]) &
                               (others.x_min[m] <= probe.x_max) &
                               (probe.y_min <= others.y_max[m]) &
                               (others.y_min[m] <= probe.y_max);
          const unsigned int j       = others.element[m];
          const bool         i_first = probe.element < j;
          found[n_found].first       = i_first ? probe.element : j;
          found[n_found].second      = i_first ? j : probe.element;
          n_found += overlap;
        }
    }

    /**
     * Tests entry `probe` of `near` against entries [probe + 1, end) and appends
     * the overlapping pairs at found[n_found]. Whether two boxes overlap, and which
     * index is the smaller, are close to coin tosses in a dense scene, so neither is
     * a branch: every pair tested is written to the next free slot, which advances
     * only on overlap. May write up to spare_pair_slots past the last pair.
     */
    inline void
    test_range(const EntriesToRead &near,
               const unsigned int   probe,
               const unsigned int   end,
               CandidatePair       *found,
               std::size_t         &n_found)
    {
#if defined(__AVX512F__) && defined(__AVX512VL__)
      const __m512d probe_x_min = _mm512_set1_pd(near.x_min[probe]);
      const __m512d probe_y_min = _mm512_set1_pd(near.y_min[probe]);
      const __m512d probe_x_max = _mm512_set1_pd(near.x_max[probe]);
      const __m512d probe_y_max = _mm512_set1_pd(near.y_max[probe]);
      const __m256i probe_index = _mm256_set1_epi32(static_cast<int>(near.element[probe]));
      for (unsigned int m = probe + 1; m < end; m += 8)
        {
          const unsigned int left = end - m;
          const __mmask8     live = left >= 8 ? __mmask8(0xff) : __mmask8((1u << left) - 1u);
          // whole-vector loads (the arrays are padded); lanes from `end` on masked off
          __mmask8 overlap = _mm512_mask_cmp_pd_mask(live, probe_x_min,
                                                     _mm512_loadu_pd(near.x_max + m),
                                                     _CMP_LE_OQ);
          overlap = _mm512_mask_cmp_pd_mask(overlap, _mm512_loadu_pd(near.x_min + m),
                                            probe_x_max, _CMP_LE_OQ);
          overlap = _mm512_mask_cmp_pd_mask(overlap, probe_y_min,
                                            _mm512_loadu_pd(near.y_max + m), _CMP_LE_OQ);
          overlap = _mm512_mask_cmp_pd_mask(overlap, _mm512_loadu_pd(near.y_min + m),
                                            probe_y_max, _CMP_LE_OQ);
          const __m256i other =
            _mm256_loadu_si256(reinterpret_cast<const __m256i *>(near.element + m));
          // (first, second) as one 64-bit lane, little-endian: first in the low half.
          // (The zero-masked forms, with every lane live, sidestep a false
          // maybe-uninitialized warning of GCC 12 about the unmasked ones.)
          const __mmask8 all     = 0xff;
          const __m512i  smaller =
            _mm512_maskz_cvtepu32_epi64(all, _mm256_min_epu32(probe_index, other));
          const __m512i larger =
            _mm512_maskz_cvtepu32_epi64(all, _mm256_max_epu32(probe_index, other));
          const __m512i packed =
            _mm512_or_si512(smaller, _mm512_maskz_slli_epi64(all, larger, 32));
          _mm512_storeu_si512(static_cast<void *>(found + n_found),
                              _mm512_maskz_compress_epi64(overlap, packed));
          n_found += static_cast<unsigned int>(__builtin_popcount(overlap));
        }
#else
      test_one_by_one(Probe(near, probe), near, probe + 1, end, found, n_found);
#endif
    }
  } // namespace



  void
  NbsDetector::gather_neighbourhoods(const RowOfCells           &current,
                                     const RowOfCells           &below,
                                     std::vector<CandidatePair> &pairs,
                                     std::size_t                &n_pairs)
  {
    // Each element is tested against the rest of its own cell, the cell to its
    // right and the three cells below: half of the 3 x 3 neighbourhood, so that
    // each pair is met once. A crowded neighbourhood is gathered into one
    // contiguous run for the vector tests; all of the row's are gathered before
    // any is tested, so that those loads need not wait for the gathering stores.
    // A sparse one (a loose scene) is tested in place, one by one, which is
    // cheaper than moving it.
    const EntriesToWrite gathered   = to_write(neighbourhood_);
    const EntriesToRead  here       = to_read(current.entries);
    const EntriesToRead  under      = to_read(below.entries);
    unsigned int         n_gathered = 0, n_cells = 0;
    for (unsigned int k = 0; k < current.n_occupied; ++k)
      {
        const unsigned int column   = current.occupied_columns[k];
        const unsigned int first[5] = {current.first_of_column[column],
                                       current.first_of_column[column + 1],
                                       below.first_of_column[column - 1],
                                       below.first_of_column[column],
                                       below.first_of_column[column + 1]};
        const unsigned int count[5] = {current.count_of_column[column],
                                       current.count_of_column[column + 1],
                                       below.count_of_column[column - 1],
                                       below.count_of_column[column],
                                       below.count_of_column[column + 1]};
        const unsigned int n_near = count[0] + count[1] + count[2] + count[3] + count[4];
        if (n_near < 2) // a lone element: nothing to test
          continue;
        if (n_near <= few_to_test_in_place)
          {
            if (pairs.size() - n_pairs < n_near * n_near + spare_pair_slots)
              make_room_for_pairs(pairs, n_pairs + n_near * n_near + spare_pair_slots);
            for (unsigned int own = first[0]; own < first[0] + count[0]; ++own)
              {
                const Probe probe(here, own);
                test_one_by_one(probe, here, own + 1, first[0] + count[0], pairs.data(),
                                n_pairs);
                test_one_by_one(probe, here, first[1], first[1] + count[1], pairs.data(),
                                n_pairs);
                for (unsigned int b = 2; b < 5; ++b)
                  test_one_by_one(probe, under, first[b], first[b] + count[b],
                                  pairs.data(), n_pairs);
              }
            n_box_tests_ += std::size_t(count[0]) * n_near -
                            std::size_t(count[0]) * (count[0] + 1) / 2;
            continue;
          }
        neighbourhoods_[n_cells++] = {n_gathered, count[0], n_near};
        for (unsigned int b = 0; b < 5; ++b)
          {
            copy_range(b < 2 ? here : under, first[b], count[b], gathered, n_gathered);
            n_gathered += count[b];
          }
      }
    n_neighbourhoods_ = n_cells;
  }



  void
  NbsDetector::test_neighbourhoods(std::vector<CandidatePair> &pairs, std::size_t &n_pairs)
  {
    const EntriesToRead gathered = to_read(neighbourhood_);
    std::size_t         n_found  = n_pairs;
    for (unsigned int c = 0; c < n_neighbourhoods_; ++c)
      {
        const Neighbourhood &cell = neighbourhoods_[c];
        for (unsigned int k = 0; k < cell.n_own; ++k)
          {
            if (pairs.size() - n_found < cell.n_near + spare_pair_slots)
              make_room_for_pairs(pairs, n_found + cell.n_near + spare_pair_slots);
            test_range(gathered, cell.first + k, cell.first + cell.n_near, pairs.data(),
                       n_found);
          }
        n_box_tests_ += std::size_t(cell.n_own) * cell.n_near -
                        std::size_t(cell.n_own) * (cell.n_own + 1) / 2;
      }
    n_pairs = n_found;
  }



  void
  NbsDetector::detect(const BoundingBoxes        &boxes,
                      const double                buffer,
                      std::vector<CandidatePair> &pairs)
  {
    n_cells_used_ = 0;
    n_box_tests_  = 0;
    if (!lists_are_clear_) // an exception left lists behind: start from scratch
      {
        std::fill(newest_block_of_row_.begin(), newest_block_of_row_.end(), none);
        std::fill(free_in_row_.begin(), free_in_row_.end(), 0);
        std::fill(head_of_column_.begin(), head_of_column_.end(), none);
        for (RowOfCells &cells : rows_of_cells_)
          {
            std::fill(cells.count_of_column.begin(), cells.count_of_column.end(), 0);
            cells.n_occupied = cells.n_entries = 0;
          }
        lists_are_clear_ = true;
      }
    const std::size_t n = boxes.size();
    if (n == 0)
      {
        pairs.clear();
        n_rows_ = n_columns_ = 0;
        return;
      }
    prepare_grid(boxes, buffer);
    prepare_storage(n);

    lists_are_clear_ = false;
    build_row_lists(boxes, buffer);

    // Sweep bottom to top, holding the cells of the current row and the one below.
    // The pairs are written over what `pairs` holds, then it is cut to length.
    std::size_t n_pairs = 0;
    RowOfCells *current = &rows_of_cells_[0], *below = &rows_of_cells_[1];
    for (unsigned int row = 0; row < n_rows_; ++row)
      {
        build_row_of_cells(row, *current);
        // every entry of this row is gathered at most twice, of the row below thrice
        neighbourhood_.make_room(2 * std::size_t(current->n_entries) + 3 * below->n_entries);
        gather_neighbourhoods(*current, *below, pairs, n_pairs);
        test_neighbourhoods(pairs, n_pairs);
        empty_row_of_cells(*below);
        std::swap(current, below);
      }
    empty_row_of_cells(*below);
    lists_are_clear_ = true;
    pairs.resize(n_pairs);
  }



  namespace
  {
    template <typename T>
    std::size_t
    bytes_of(const std::vector<T> &v)
    {
      return v.capacity() * sizeof(T);
    }

    template <typename Arrays>
    std::size_t
    bytes_of_arrays(const Arrays &a)
    {
      return bytes_of(a.x_min) + bytes_of(a.y_min) + bytes_of(a.x_max) + bytes_of(a.y_max) +
             bytes_of(a.element);
    }
  } // namespace



  std::size_t
  NbsDetector::memory_consumption() const
  {
    std::size_t bytes = sizeof(*this) + bytes_of(entries_) + bytes_of(next_block_) +
                        bytes_of(newest_block_of_row_) + bytes_of(free_in_row_) +
                        bytes_of(head_of_column_) + bytes_of(next_in_cell_) +
                        bytes_of_arrays(neighbourhood_) + bytes_of(neighbourhoods_);
    for (const RowOfCells &cells : rows_of_cells_)
      bytes += bytes_of_arrays(cells.entries) + bytes_of(cells.first_of_column) +
               bytes_of(cells.count_of_column) + bytes_of(cells.occupied_columns);
    return bytes;
  }



  void
  brute_force_candidates(const BoundingBoxes        &boxes,
                         const double                buffer,
                         std::vector<CandidatePair> &pairs)
  {
    pairs.clear();
    const std::size_t n = boxes.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (enlarged_boxes_overlap(boxes, buffer, i, j))
          pairs.emplace_back(static_cast<unsigned int>(i), static_cast<unsigned int>(j));
  }



  void
  RedetectionTrigger::record(const std::vector<double> &node_x,
                             const std::vector<double> &node_y)
  {
    if (node_x.size() != node_y.size())
      throw std::invalid_argument("RedetectionTrigger::record: x and y differ in length");
    recorded_x_.assign(node_x.begin(), node_x.end());
    recorded_y_.assign(node_y.begin(), node_y.end());
    has_record_ = true;
  }



  double
  RedetectionTrigger::largest_travel_squared(const std::vector<double> &node_x,
                                             const std::vector<double> &node_y) const
  {
    constexpr double  never = std::numeric_limits<double>::infinity();
    const std::size_t n     = recorded_x_.size();
    if (!has_record_ || node_x.size() != n || node_y.size() != n)
      return never;
    const double *x = node_x.data(), *y = node_y.data();
    const double *x0 = recorded_x_.data(), *y0 = recorded_y_.data();
    double        largest  = 0.0;
    bool          not_finite = false;
    for (std::size_t i = 0; i < n; ++i) // vectorises: no exit inside
      {
        const double dx = x[i] - x0[i], dy = y[i] - y0[i], d2 = dx * dx + dy * dy;
        largest = std::max(largest, d2);
        not_finite |= !(d2 <= never); // NaN
      }
    return not_finite ? never : largest;
  }

  bool
  RedetectionTrigger::needs_redetection(const std::vector<double> &node_x,
                                        const std::vector<double> &node_y,
                                        const double               buffer) const
  {
    const double travel = allowed_travel(buffer);
    return !(largest_travel_squared(node_x, node_y) <= travel * travel);
  }
} // namespace rc_fdem::contact
