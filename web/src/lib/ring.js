// A fixed-capacity ring of numeric columns for the live stream (no allocation per sample): the
// oldest row is overwritten once full. Not thread-safe (the page has one thread).
export class ring {
  // columns: names; capacity: rows kept.
  constructor(columns, capacity) {
    this.capacity = capacity;
    this.size = 0;
    this.head = 0;  // index of the next write
    this.cols = Object.fromEntries(columns.map((c) => [c, new Float64Array(capacity)]));
  }

  push(row) {
    for (const c in this.cols) this.cols[c][this.head] = row[c] ?? NaN;
    this.head = (this.head + 1) % this.capacity;
    if (this.size < this.capacity) this.size += 1;
  }

  clear() { this.size = 0; this.head = 0; }

  // Column c in age order (oldest first) as a new array of `size` numbers.
  column(c) {
    const src = this.cols[c], out = new Array(this.size);
    const start = (this.head - this.size + this.capacity) % this.capacity;
    for (let i = 0; i < this.size; i++) out[i] = src[(start + i) % this.capacity];
    return out;
  }

  // The newest value of column c, or undefined when empty.
  last(c) {
    return this.size ? this.cols[c][(this.head - 1 + this.capacity) % this.capacity] : undefined;
  }

  // Rows whose column `t` is at least t_min (oldest first), as {column: array}.
  since(t, t_min, columns) {
    const all = this.column(t);
    let i = 0;
    while (i < all.length && all[i] < t_min) i++;
    const out = { [t]: all.slice(i) };
    for (const c of columns) out[c] = this.column(c).slice(i);
    return out;
  }
}
