// Step 5 (the edge test) as the read-out of the vEDM's frame store: the read-out engine that
// hls/rtl/vedm_stream.sv instantiates with EDGE = 1. It reads the finished vector field in
// raster order and emits, per pixel, its vector and the skeleton flag the core's
// topogrid::edge_test sets (the rule as hls/include/topogrid_hls/edge_rule.h states it, from
// core/skeleton/src/edge.cpp):
//
//   a pixel c with a vector (reached: not a seed) is an edge when
//   - with the Extended GVG rule (L != 0): |c|^2 <= L^2/4 and some 8-neighbour's |n|^2 > L^2/4;
//     or else
//   - the larger squared jump to the right or the lower neighbour, |V(n) - V(c)|^2, reaches
//     D^2 (M >= 2D: D in half pixels), and the vector at the midpoint of the two seeds
//     ((2x + dx_c + dx_n + [right] + 1) >> 1, likewise y) is outside the box, has none, or has
//     |a|^2 >= ceil(D^2 / 4) (M' >= D).
//
// One pixel per two clocks (a tick): the frame store's port gives the raster read in the
// first clock and the read at the midpoint, which may lie anywhere in the frame, in the second.
// Two row buffers hold the rows above the incoming pixel, each word with the bit
// |v|^2 > L^2/4, and a 3 x 3 window of registers the neighbourhood of the pixel being tested,
// which trails the raster read by w + 1 pixels. Squares come from ROMs of i^2 (one block RAM
// each, no multiplier): two for the incoming pixel's norm, four for the two jumps, two for the
// midpoint's norm. Per tick, each stage's registers load at the end of the second clock.
//
// Stages: IN (the raster word), SQ (its norm, the window moves), J (jumps, the midpoint
// candidates, the Extended GVG bits), MP (the midpoint chosen; its read), T (its norm, the
// flag; into the output FIFO). The row buffers are vedm_line_ram (hls/rtl/vedm_stream.sv).
/* verilator lint_off DECLFILENAME */
module vedm_edge_readout #(
    parameter int W  = 64,
    parameter int H  = 64,
    parameter int CW = 8
) (
    input  logic                  clk,
    input  logic                  rst,
    input  logic                  start,     // a finished frame store, its size and D, L
    input  logic [$clog2(W)-1:0]  start_lx,  // w - 1
    input  logic [$clog2(H)-1:0]  start_ly,  // h - 1
    input  logic [15:0]           start_d,   // robot radius D in half pixels (2 ..)
    input  logic [15:0]           start_l,   // Extended GVG distance L in half pixels (0: off)
    output logic                  busy,      // the frame store is in use
    output logic                  fs_ce,
    output logic [$clog2(W)+$clog2(H)-1:0] fs_addr,
    input  logic [2*CW-1:0]       fs_rdata,
    output logic                  out_valid,
    input  logic                  out_ready,
    output logic [CW-1:0]         out_dx,
    output logic [CW-1:0]         out_dy,
    output logic                  out_edge,
    output logic                  out_last
);
  localparam int XB = $clog2(W);
  localparam int YB = $clog2(H);
  localparam int DW = 2 * CW;
  localparam int MB = (XB > YB ? XB : YB) + 1;  // |a difference of two vectors| < 2**MB
  localparam int QB = 2 * MB + 2;               // squares, sums of two, thresholds
  localparam int PB = (XB > YB ? XB : YB) + 3 > CW + 1 ? (XB > YB ? XB : YB) + 3 : CW + 1;  // signed
                                                // doubled coordinates of a midpoint
  localparam logic [CW-1:0] NONE = {1'b1, {(CW - 1) {1'b0}}};
  localparam logic [DW-1:0] CLOSED = {NONE, NONE};

  /* verilator lint_off UNUSEDSIGNAL */  // dy is a tag when dx is NONE
  function automatic logic valid(input logic [DW-1:0] v);
    valid = v[DW-1:CW] != NONE;
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */
  // |a - b| of two coordinates, and |a|, as ROM addresses (exact for real vectors)
  function automatic [MB-1:0] absdiff(input logic [CW-1:0] a, input logic [CW-1:0] b);
    logic [CW:0] d;
    d = {a[CW-1], a} - {b[CW-1], b};
    if (d[CW]) d = -d;
    absdiff = d[MB-1:0];
  endfunction
  function automatic [MB-1:0] absval(input logic [CW-1:0] a);
    absval = absdiff(a, '0);
  endfunction

  // ---- the frame's parameters; the thresholds squared by shift and add, before the reads
  logic [XB-1:0] lx;
  logic [YB-1:0] ly;
  logic [MB:0] dm, lm;  // D and L clamped: beyond the clamp no jump / norm can reach them
  logic [QB-1:0] dd, ll, d2, l2;
  logic egvg;
  logic [$clog2(MB + 2)-1:0] prep;  // squaring steps left
  wire [QB-1:0] m_min2 = d2, mp_min2 = (d2 + QB'(3)) >> 2, l2_floor = l2 >> 2;
  localparam logic [MB:0] CLAMP = '1;

  // ---- the tick: ph 0 issues reads, ph 1 loads the stages
  logic run, ph;
  logic [2:0] count;  // output FIFO
  wire tick0 = run && prep == '0 && !ph && count != 3'd4;  // a tick starts: room for its output
  wire load = ph;                                           // the end of a tick

  // raster position of the incoming read (rows beyond the frame read nothing)
  logic [XB-1:0] rx;
  logic [YB+1:0] ry;
  wire r_real = ry <= (YB + 2)'(ly);

  // ---- IN: the raster word
  logic [DW-1:0] v_in;
  logic in_ok;  // a position (real or beyond the frame) is in IN
  logic [XB-1:0] in_x;

  // ---- ROMs of squares, read in ph 0
  logic [MB-1:0] rom_a[8];
  logic [2*MB-1:0] rom_q[8];
  for (genvar i = 0; i < 8; i++) begin : g_rom
    vedm_square_rom #(.AB(MB)) rom (.clk(clk), .re(tick0), .a(rom_a[i]), .q(rom_q[i]));
  end

  // ---- SQ: the incoming word's norm; the row buffers; the window
  logic [DW:0] rb1_q, rb2_q;  // {word, far}: the rows one and two above the incoming pixel
  wire [QB-1:0] in_n2 = QB'(rom_q[0]) + QB'(rom_q[1]);
  wire in_far = egvg && valid(v_in) && in_n2 > l2_floor;
  vedm_line_ram #(.AW(XB), .DW(DW + 1)) rb1 (
      .clk(clk), .re(tick0), .raddr(in_x), .rdata(rb1_q),
      .we(load && in_ok), .waddr(in_x), .wdata({v_in, in_far}));
  vedm_line_ram #(.AW(XB), .DW(DW + 1)) rb2 (
      .clk(clk), .re(tick0), .raddr(in_x), .rdata(rb2_q),
      .we(load && in_ok), .waddr(in_x), .wdata(rb1_q));
  logic [DW:0] win[3][3];  // [row: above, centre, below][column: left, centre, right]
  logic [XB:0] lag;        // SQ ticks so far, up to w + 1: the window is full
  logic [XB-1:0] cx;
  logic [YB-1:0] cy;
  logic c_ok, c_done;      // the window's centre is a pixel of the frame; the last one passed

  // ---- J: jumps, midpoint candidates, Extended GVG
  wire [DW-1:0] wc = win[1][1][DW:1], wr = win[1][2][DW:1], wb = win[2][1][DW:1];
  wire c_x0 = cx == '0, c_xl = cx == lx, c_y0 = cy == '0, c_yl = cy == ly;
  wire r_ok = !c_xl && valid(wr), b_ok = !c_yl && valid(wb);
  always_comb begin
    rom_a[0] = absval(v_in[DW-1:CW]);
    rom_a[1] = absval(v_in[CW-1:0]);
    rom_a[2] = absdiff(wr[DW-1:CW], wc[DW-1:CW]);
    rom_a[3] = absdiff(wr[CW-1:0], wc[CW-1:0]);
    rom_a[4] = absdiff(wb[DW-1:CW], wc[DW-1:CW]);
    rom_a[5] = absdiff(wb[CW-1:0], wc[CW-1:0]);
  end
  logic nb_far;
  always_comb begin
    nb_far = 1'b0;
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++)
        if (!(r == 1 && c == 1) && !(r == 0 && c_y0) && !(r == 2 && c_yl) && !(c == 0 && c_x0) &&
            !(c == 2 && c_xl))
          nb_far = nb_far | win[r][c][0];
  end
  // 2 * coordinate + dx_c + dx_n (+ 1 along the jump's axis): twice the midpoint, rounded later
  function automatic [PB-1:0] twice_mid(input logic [PB-1:0] two_p, input logic [CW-1:0] a,
                                        input logic [CW-1:0] b, input logic plus);
    twice_mid = two_p + {{(PB - CW) {a[CW-1]}}, a} + {{(PB - CW) {b[CW-1]}}, b} + {{(PB - 1) {1'b0}}, plus};
  endfunction
  // the jumps' squares (ROMs 2-5, read in ph 0 from the window) and the test on them
  wire [QB-1:0] mr2 = r_ok ? QB'(rom_q[2]) + QB'(rom_q[3]) : '0;
  wire [QB-1:0] md2 = b_ok ? QB'(rom_q[4]) + QB'(rom_q[5]) : '0;
  logic j_ok, j_last, j_has, j_cfar, j_nbfar, j_along, j_pass;
  logic [DW-1:0] j_c;
  logic [PB-1:0] j_sxr, j_syr, j_sxb, j_syb;

  // ---- MP: the midpoint of the chosen jump and its read (ph 1)
  logic m_ok, m_last, m_known, m_edge, m_pass, m_in;
  logic [DW-1:0] m_c;
  logic [XB-1:0] m_ax;
  logic [YB-1:0] m_ay;
  // the midpoint of the chosen jump, rounded (half up) from twice it, and whether it is in the box
  wire [PB-1:0] ax2 = (j_along ? j_sxr : j_sxb) + PB'(1), ay2 = (j_along ? j_syr : j_syb) + PB'(1);
  wire j_in = !ax2[PB-1] && !ay2[PB-1] && ax2[PB-2:1] <= (PB - 2)'(lx) && ay2[PB-2:1] <= (PB - 2)'(ly);

  // ---- T: the midpoint's norm and the flag
  logic t_ok, t_last, t_known, t_edge, t_pass, t_in, t_mvalid;
  logic [DW-1:0] t_c;
  wire [QB-1:0] a_n2 = QB'(rom_q[6]) + QB'(rom_q[7]);
  always_comb begin
    rom_a[6] = absval(fs_rdata[DW-1:CW]);
    rom_a[7] = absval(fs_rdata[CW-1:0]);
  end
  wire t_flag = t_known ? t_edge : t_pass && !(t_in && t_mvalid && a_n2 < mp_min2);

  // ---- the frame store port: ph 0 the raster word, ph 1 the midpoint
  wire mp_read = ph && m_ok && m_in;
  assign fs_ce = (tick0 && r_real) || mp_read;
  assign fs_addr = ph ? {m_ay, m_ax} : {ry[YB-1:0], rx};

  // ---- output FIFO (vedm_out_fifo: hls/rtl/vedm_stream.sv)
  wire push = load && t_ok;
  logic [DW+1:0] head_w;
  vedm_out_fifo #(.DW(DW + 2)) fifo (
      .clk(clk), .rst(rst), .push(push), .wdata({t_last, t_flag, t_c}), .pop(out_valid && out_ready),
      .count(count), .head(head_w));

  always_ff @(posedge clk) begin
    if (rst) begin
      run <= 1'b0;
      busy <= 1'b0;
      ph <= 1'b0;
      prep <= '0;
      in_ok <= 1'b0;
      c_ok <= 1'b0;
      j_ok <= 1'b0;
      m_ok <= 1'b0;
      t_ok <= 1'b0;
    end else begin
      if (start) begin
        run <= 1'b1;
        busy <= 1'b1;
        lx <= start_lx;
        ly <= start_ly;
        dm <= start_d > 16'(CLAMP) ? CLAMP : (MB + 1)'(start_d);
        lm <= start_l > 16'(CLAMP) ? CLAMP : (MB + 1)'(start_l);
        dd <= start_d > 16'(CLAMP) ? QB'(CLAMP) : QB'(start_d);
        ll <= start_l > 16'(CLAMP) ? QB'(CLAMP) : QB'(start_l);
        d2 <= '0;
        l2 <= '0;
        egvg <= start_l != '0;
        prep <= ($clog2(MB + 2))'(MB + 1);
        rx <= '0;
        ry <= '0;
        in_ok <= 1'b0;
        lag <= '0;
        c_ok <= 1'b0;
        c_done <= 1'b0;
        j_ok <= 1'b0;
        m_ok <= 1'b0;
        t_ok <= 1'b0;
      end else if (prep != '0) begin  // d2 += dd * (bit of dm), both shifted
        if (dm[0]) d2 <= d2 + dd;
        if (lm[0]) l2 <= l2 + ll;
        dm <= dm >> 1;
        lm <= lm >> 1;
        dd <= dd << 1;
        ll <= ll << 1;
        prep <= prep - 1'b1;
      end else if (tick0) begin
        ph <= 1'b1;
      end else if (ph) begin
        ph <= 1'b0;
        // IN
        in_ok <= 1'b1;
        v_in <= r_real ? fs_rdata : CLOSED;
        in_x <= rx;
        {ry, rx} <= rx == lx ? {ry + 1'b1, {$bits(rx){1'b0}}} : {ry, rx + 1'b1};  // raster order
        // SQ: the window moves one column; its new right column is the incoming word's
        if (in_ok) begin
          for (int r = 0; r < 3; r++) begin
            win[r][0] <= win[r][1];
            win[r][1] <= win[r][2];
          end
          win[0][2] <= rb2_q;
          win[1][2] <= rb1_q;
          win[2][2] <= {v_in, in_far};
          if (lag != (XB + 1)'(lx) + (XB + 1)'(2)) lag <= lag + 1'b1;
          if (lag == (XB + 1)'(lx) + (XB + 1)'(2) && !c_ok && !c_done) begin  // t = w + 1: centre 0
            c_ok <= 1'b1;
            cx <= '0;
            cy <= '0;
          end else if (c_ok) begin
            {cy, cx} <= cx == lx ? {cy + 1'b1, {$bits(cx){1'b0}}} : {cy, cx + 1'b1};  // raster order
            if (cx == lx && cy == ly) begin
              c_ok <= 1'b0;
              c_done <= 1'b1;
            end
          end
        end
        // J
        j_ok <= c_ok;
        j_last <= c_xl && c_yl;
        j_c <= wc;
        j_has <= valid(wc) && wc != '0;
        j_cfar <= win[1][1][0];
        j_nbfar <= nb_far;
        j_along <= mr2 >= md2;
        j_pass <= mr2 >= md2 ? mr2 >= m_min2 : md2 >= m_min2;
        j_sxr <= twice_mid(PB'({cx, 1'b0}), wc[DW-1:CW], wr[DW-1:CW], 1'b1);
        j_syr <= twice_mid(PB'({cy, 1'b0}), wc[CW-1:0], wr[CW-1:0], 1'b0);
        j_sxb <= twice_mid(PB'({cx, 1'b0}), wc[DW-1:CW], wb[DW-1:CW], 1'b0);
        j_syb <= twice_mid(PB'({cy, 1'b0}), wc[CW-1:0], wb[CW-1:0], 1'b1);
        // MP
        m_ok <= j_ok;
        m_last <= j_last;
        m_c <= j_c;
        m_known <= !j_has || (egvg && (j_cfar || j_nbfar));
        m_edge <= j_has && egvg && !j_cfar && j_nbfar;
        m_pass <= j_pass;
        m_ax <= ax2[XB:1];
        m_ay <= ay2[YB:1];
        m_in <= j_in;
        // T
        t_ok <= m_ok;
        t_last <= m_last;
        t_c <= m_c;
        t_known <= m_known;
        t_edge <= m_edge;
        t_pass <= m_pass;
        t_in <= m_in;
        if (push && t_last) begin
          run <= 1'b0;
          busy <= 1'b0;
        end
      end
      if (!ph && !start) t_mvalid <= valid(fs_rdata);  // the midpoint word, in its ph 0
    end
  end

  assign out_valid = count != '0;
  assign out_dx = head_w[DW-1:CW];
  assign out_dy = valid(head_w[DW-1:0]) ? head_w[CW-1:0] : NONE;
  assign out_edge = head_w[DW];
  assign out_last = head_w[DW+1];
endmodule

// A ROM of squares: q = a * a one clock after a read.
module vedm_square_rom #(
    parameter int AB = 8
) (
    input  logic            clk,
    input  logic            re,
    input  logic [AB-1:0]   a,
    output logic [2*AB-1:0] q
);
  logic [2*AB-1:0] mem[1 << AB];
  initial for (int i = 0; i < (1 << AB); i++) mem[i] = (2 * AB)'(i * i);
  always_ff @(posedge clk) if (re) q <= mem[a];
endmodule
