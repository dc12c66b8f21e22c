#pragma once

#include <cstddef>
#include <utility>
#include <vector>

/**
 * Broad-phase contact detection: which pairs of elements may touch.
 *
 * NBS (no binary search) algorithm of Munjiza & Andrews, IJNME 43 (1998) 131:
 * square cells at least as large as the largest (enlarged) element, each element
 * in exactly one cell, singly linked lists per row and per cell column, no sorting.
 * Time O(N + n_rows), memory O(N + n_rows + n_columns), whatever the packing.
 * The algorithm, its proof and measured figures: doc/theory/contact_detection.md.
 */
namespace rc_fdem::contact
{
  /** Axis-aligned bounding boxes, structure of arrays, one entry per element [m]. */
  struct BoundingBoxes
  {
    std::vector<double> x_min, y_min, x_max, y_max;

    std::size_t
    size() const
    {
      return x_min.size();
    }

    /** Resizes all four arrays; allocates only when `n_elements` exceeds the capacity. */
    void
    resize(std::size_t n_elements);
  };

  /** Two element indices, first < second. */
  using CandidatePair = std::pair<unsigned int, unsigned int>;

  /**
   * Bounding boxes of triangles from vertex-major coordinates: vertex a (0, 1, 2)
   * of triangle e is (vertex_x[a * n + e], vertex_y[a * n + e]), n = vertex_x.size() / 3.
   * Throws std::invalid_argument if the arrays differ in length or are not 3n long.
   */
  void
  triangle_bounding_boxes(const std::vector<double> &vertex_x,
                          const std::vector<double> &vertex_y,
                          BoundingBoxes             &boxes);

  /**
   * True if the boxes of elements i and j, each enlarged by `buffer` on every side,
   * overlap or touch. The single definition of a candidate pair, shared by the
   * detector and the brute-force reference so that both decide alike to the last bit.
   */
  inline bool
  enlarged_boxes_overlap(const BoundingBoxes &boxes,
                         const double         buffer,
                         const std::size_t    i,
                         const std::size_t    j)
  {
    return boxes.x_min[i] - buffer <= boxes.x_max[j] + buffer &&
           boxes.x_min[j] - buffer <= boxes.x_max[i] + buffer &&
           boxes.y_min[i] - buffer <= boxes.y_max[j] + buffer &&
           boxes.y_min[j] - buffer <= boxes.y_max[i] + buffer;
  }

  /**
   * NBS detector. Keeps its work arrays between calls: after the first detection on
   * a scene of a given size and extent it does not allocate (nor does `pairs`, if the
   * caller passes the same vector again). Single-threaded; the output order depends
   * only on the input, and is the same with or without the AVX-512 kernels.
   *
   * How (details in the theory note): one pass maps each element, by the lower-left
   * corner of its box, to a row, appending it to that row's linked list (of blocks
   * of entries, so that the sweep reads them in runs); the sweep then takes the
   * rows bottom to top, links each row's elements into per-column lists, lays the
   * cells out contiguously and tests every element against its own cell, the cell
   * to the right and the three cells below.
   */
  class NbsDetector
  {
  public:
    /**
     * Replaces the contents of `pairs` by every pair (i, j), i < j, whose boxes
     * enlarged by `buffer` [m] on each side overlap or touch: exactly the set that
     * brute_force_candidates() gives, in a deterministic order (row by row, bottom
     * to top). Boxes need x_min <= x_max and y_min <= y_max; elements may differ in
     * size as much as they like (the cells follow the largest).
     * Throws std::invalid_argument for a negative or non-finite buffer, a non-finite
     * or inverted box, arrays of different lengths or more than 2^32 - 2 elements;
     * `pairs` is then unspecified, the detector still usable.
     */
    void
    detect(const BoundingBoxes        &boxes,
           double                      buffer,
           std::vector<CandidatePair> &pairs);

    /** Cells holding at least one element in the last detection. */
    unsigned int
    n_cells_used() const
    {
      return n_cells_used_;
    }

    /** Rows and columns of the grid of the last detection. */
    unsigned int
    n_rows() const
    {
      return n_rows_;
    }

    unsigned int
    n_columns() const
    {
      return n_columns_;
    }

    /** Side of the square cells of the last detection [m]. */
    double
    cell_size() const
    {
      return cell_size_;
    }

    /** Bytes held by the detector's work arrays (not counting `pairs`). */
    std::size_t
    memory_consumption() const;

    /** Pairs of boxes compared in the last detection (a measure of its work). */
    std::size_t
    n_box_tests() const
    {
      return n_box_tests_;
    }

    /**
     * Largest number of rows or columns the grid may have (about 1.3 km of 5 mm
     * cells). A scene spread wider (a fragment flown far away) gets larger cells:
     * still exact, only slower where elements crowd into fewer cells. Bounds the
     * per-row and per-column arrays at about 12 MB.
     */
    static constexpr unsigned int max_cells_per_axis = 1u << 18;

  private:
    static constexpr unsigned int none = ~0u;

    /** An element as the sweep needs it: enlarged box, index, column. */
    struct Entry
    {
      double       x_min, y_min, x_max, y_max; // enlarged by the buffer [m]
      unsigned int element;
      unsigned int column; // shifted by one, so that column - 1 is never negative
    };

    /**
     * Entries as the pair tests read them, structure of arrays, with spare entries
     * at the end so that vector code may load and store eight at a time.
     */
    struct EntryArrays
    {
      static constexpr unsigned int padding = 8;

      std::vector<double>       x_min, y_min, x_max, y_max; // enlarged [m]
      std::vector<unsigned int> element;

      /** Room for n entries plus the padding; allocates only when that grows. */
      void
      make_room(std::size_t n);
    };

    /** One row of cells: its entries cell by cell, and where each cell starts. */
    struct RowOfCells
    {
      EntryArrays               entries;
      std::vector<unsigned int> first_of_column;  // n_columns + 2
      std::vector<unsigned int> count_of_column;  // n_columns + 2, 0 when unoccupied
      std::vector<unsigned int> occupied_columns; // in order of first occupation
      unsigned int              n_occupied = 0;
      unsigned int              n_entries  = 0;
    };

    void
    prepare_grid(const BoundingBoxes &boxes, double buffer);

    void
    prepare_storage(std::size_t n_elements);

    void
    build_row_lists(const BoundingBoxes &boxes, double buffer);

    void
    build_row_of_cells(unsigned int row, RowOfCells &cells);

    void
    empty_row_of_cells(RowOfCells &cells) const;

    void
    gather_neighbourhoods(const RowOfCells           &current,
                          const RowOfCells           &below,
                          std::vector<CandidatePair> &pairs,
                          std::size_t                &n_pairs);

    void
    test_neighbourhoods(std::vector<CandidatePair> &pairs, std::size_t &n_pairs);

    static void
    make_room_for_pairs(std::vector<CandidatePair> &pairs, std::size_t n_needed);

    // grid of the current detection
    double       origin_x_ = 0.0, origin_y_ = 0.0; // [m]
    double       cell_size_ = 0.0;                 // [m]
    double       inverse_cell_size_ = 0.0;         // [1/m]
    unsigned int n_rows_ = 0, n_columns_ = 0;

    // Row lists: linked lists of blocks of `block_size_` entries, so that an element
    // is written once, in input order, and the sweep then reads each row's entries
    // in runs instead of chasing one pointer per element through memory.
    unsigned int              block_size_ = 1;
    std::vector<Entry>        entries_;          // the blocks, one after another
    std::vector<unsigned int> next_block_;       // per block: older block of the row
    std::vector<unsigned int> newest_block_of_row_; // `none` outside detect()
    std::vector<unsigned int> free_in_row_;         // free slots of the newest block, 0 outside
    unsigned int              n_blocks_used_ = 0;

    // Column lists (one per cell of the row being built), linking entry slots.
    std::vector<unsigned int> head_of_column_; // n_columns + 2, `none` outside a row
    std::vector<unsigned int> next_in_cell_;   // per entry slot
    RowOfCells                rows_of_cells_[2]; // the current row and the one below
    bool                      lists_are_clear_ = true; // false if a detection was interrupted

    /** A cell's own entries and those of its half-neighbourhood, in neighbourhood_. */
    struct Neighbourhood
    {
      unsigned int first;  // position of the cell's first own entry
      unsigned int n_own;  // its own entries, followed by the neighbours'
      unsigned int n_near; // own + neighbours
    };

    // The cells of the current row, each with its half-neighbourhood, side by side.
    EntryArrays                neighbourhood_;
    std::vector<Neighbourhood> neighbourhoods_;
    unsigned int               n_neighbourhoods_ = 0;

    unsigned int n_cells_used_ = 0;
    std::size_t  n_box_tests_  = 0;
  };

  /**
   * Reference for tests: all pairs i < j for which enlarged_boxes_overlap() holds,
   * found by comparing every pair, O(N^2), in lexicographic order.
   */
  void
  brute_force_candidates(const BoundingBoxes        &boxes,
                         double                      buffer,
                         std::vector<CandidatePair> &pairs);

  /**
   * Says when the candidate list is out of date. With boxes enlarged by `buffer`
   * on each side, two elements left out of the list are more than 2 buffer apart
   * along some axis; while no node has moved more than buffer / 2 from where it
   * was at the last detection, that gap has closed by at most buffer, so no
   * contact can have been missed (proof in doc/theory/contact_detection.md).
   */
  class RedetectionTrigger
  {
  public:
    /** Stores the node positions [m] of a detection (allocates only if they grew). */
    void
    record(const std::vector<double> &node_x, const std::vector<double> &node_y);

    /**
     * True if any node is more than buffer / 2 [m] from its recorded position, or
     * has a non-finite coordinate, or if the node count changed or nothing was
     * recorded. Does not allocate.
     */
    bool
    needs_redetection(const std::vector<double> &node_x,
                      const std::vector<double> &node_y,
                      double                     buffer) const;

    /**
     * The square of the largest distance [m^2] any node has moved since the recorded
     * detection: +infinity if a coordinate is not finite, the node count changed or
     * nothing was recorded. Does not allocate.
     */
    double
    largest_travel_squared(const std::vector<double> &node_x, const std::vector<double> &node_y) const;

    /** Largest distance a node may move between detections for a given buffer [m]. */
    static double
    allowed_travel(const double buffer)
    {
      return 0.5 * buffer;
    }

    /** The recorded positions, for a checkpoint; restore() puts them back. */
    const std::vector<double> &
    recorded_x() const
    {
      return recorded_x_;
    }
    const std::vector<double> &
    recorded_y() const
    {
      return recorded_y_;
    }
    bool
    has_record() const
    {
      return has_record_;
    }
    void
    restore(std::vector<double> x, std::vector<double> y, const bool has_record)
    {
      recorded_x_ = std::move(x), recorded_y_ = std::move(y), has_record_ = has_record;
    }

  private:
    std::vector<double> recorded_x_, recorded_y_;
    bool                has_record_ = false;
  };
} // namespace rc_fdem::contact
