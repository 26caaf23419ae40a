// Step 4 (Danielsson's vector distance map) as a streaming circuit: the architecture of the
// HLS kernel (hls/include/topogrid_hls/vedm_hls.h), written by hand for Yosys and Verilator.
//
// Stream in : one 2-bit class per pixel of a cfg_w x cfg_h frame, rows top to bottom, each
//             left to right (bit 0 reached, bit 1 seed: the core's flag values).
// Stream out: (dx, dy) per pixel, in the same order; NONE where the pixel has no vector.
//             out_last marks the frame's last pixel. Both are valid/ready.
// cfg_w, cfg_h must hold the frame's size from its first input to its last output.
//
// Per row, four sub-passes, one pixel per clock each (the order of core/skeleton/src/vedm.cpp):
//   A  forward, left to right: W (carried), NW, N, NE  - the input stream (first pair) or
//                                                        the frame store gives the word
//   B  forward, right to left: E (carried)             - writes the frame store
//   C  backward, right to left: E (carried), SW, S, SE - reads the frame store
//   D  backward, left to right: W (carried)            - writes the frame store back and
//                                                        counts reached pixels without a vector
// The pair of passes is repeated while it leaves a reached pixel without a vector and gave one
// its first vector (the core's rule); then R reads the frame store out, one pixel per clock.
// The frame store has a single port: a turnaround step (T) separates a step that writes it
// from one that reads it (B to C, D to C, D to A or R, and B to A from the second pair on).
// The pipeline is two stages deep: P issues the RAM reads of a step, E executes it one clock
// later.
//
// One line buffer of W words serves all four sub-passes in place (a sub-pass holds the other
// row's words x-1..x+1 in a window of two registers plus the RAM output, and overwrites word
// x with its own result); it also buffers the row that B and D walk back over.
//
// The only loop-carried path is the carried neighbour: its squared norm is updated by adding
// 1 +- 2*dx to the carried norm, so the loop holds an adder, two comparators and a mux, and
// the multipliers (norms of the window candidates and the current word) sit outside it.
//
// Word = {dx, dy}. dx == NONE: no vector; then dy == 0 means "reached, may still get one" and
// dy == NONE "not reached, never updated". Seeds hold (0, 0), which nothing can replace.
module vedm_stream #(
    parameter int W  = 64,  // widest frame (a power of two, at most 2**(CW-1))
    parameter int H  = 64,  // tallest frame (a power of two, at most 2**(CW-1))
    parameter int CW = 8    // bits of dx and dy
) (
    input  logic          clk,
    input  logic          rst,        // synchronous, active high
    input  logic [15:0]   cfg_w,      // 1 .. W
    input  logic [15:0]   cfg_h,      // 1 .. H
    input  logic          in_valid,
    output logic          in_ready,
    input  logic [1:0]    in_class,
    output logic          out_valid,
    input  logic          out_ready,
    output logic [CW-1:0] out_dx,
    output logic [CW-1:0] out_dy,
    output logic          out_last
);
  localparam int XB = $clog2(W);
  localparam int YB = $clog2(H);
  localparam int DW = 2 * CW;  // a word
  localparam int NB = 2 * CW;  // a squared norm: at most 2 * (2**(CW-1) - 1)**2
  localparam logic [CW-1:0] NONE = {1'b1, {(CW - 1) {1'b0}}};
  localparam logic [CW-1:0] ZERO = '0;
  localparam logic [DW-1:0] CLOSED = {NONE, NONE};
  localparam logic [DW-1:0] OPEN = {NONE, ZERO};

  typedef enum logic [2:0] {
    PH_A,
    PH_B,
    PH_C,
    PH_D,
    PH_TURN,  // bubble between a frame store write and a read (bit 2: no vector work)
    PH_IDLE,  // bubble after reset
    PH_R      // read-out of the frame store
  } phase_t;

  initial begin
    if ((1 << XB) != W || (1 << YB) != H || W < 2 || H < 2) $error("W and H must be powers of two >= 2");
    if (W > (1 << (CW - 1)) || H > (1 << (CW - 1))) $error("vectors of a W x H frame do not fit in CW bits");
  end

  function automatic [NB-1:0] norm2(input logic signed [CW-1:0] a, input logic signed [CW-1:0] b);
    logic signed [NB-1:0] a2, b2;
    a2 = NB'(a) * NB'(a);
    b2 = NB'(b) * NB'(b);
    norm2 = NB'(a2 + b2);
  endfunction

  /* verilator lint_off UNUSEDSIGNAL */  // dy is the open/closed tag when dx is NONE
  function automatic logic has_vector(input logic [DW-1:0] v);
    has_vector = v[DW-1:CW] != NONE;
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // A candidate: neighbour v at offset (ox, oy), or none.
  function automatic [DW-1:0] shifted(input logic [DW-1:0] v, input logic signed [1:0] ox,
                                      input logic signed [1:0] oy);
    shifted = {CW'($signed(v[DW-1:CW]) + CW'(ox)), CW'($signed(v[CW-1:0]) + CW'(oy))};
  endfunction

  wire [XB-1:0] last_x = XB'(cfg_w - 16'd1);
  wire [YB-1:0] last_y = YB'(cfg_h - 16'd1);

  // ---- stage E: the step being executed
  phase_t e_ph;
  logic [XB-1:0] e_x;
  logic [YB-1:0] e_y;
  phase_t t_ph;        // where a turnaround step goes on
  logic again;         // second or later pair: A reads the frame store, not the input
  localparam int CB = XB + YB + 1;  // a pixel count, 0 .. W*H
  logic [CB-1:0] missing, missing_before;  // reached pixels without a vector: this pair, last
  logic d_open;       // the last D step left its pixel without a vector (counted a clock late)
  logic repeat_pair;  // at the turnaround after a pair: the pair is run again
  // ---- stage P: the next step, whose RAM reads are issued while E executes. It is a function
  // of E and the configuration, so a new frame size applies from the frame's first pixel.
  phase_t p_ph;
  logic [XB-1:0] p_x;
  logic [YB-1:0] p_y;
  // Next phase and where a turnaround goes on (n_t): P's position is already the target's.
  phase_t n_t;
  always_comb begin
    p_ph = e_ph;
    p_x = e_x;
    p_y = e_y;
    n_t = t_ph;
    case (e_ph)
      PH_A:
      if (e_x == last_x) p_ph = PH_B;
      else p_x = e_x + 1'b1;
      PH_B:
      if (e_x != '0) p_x = e_x - 1'b1;
      else if (e_y == last_y) begin
        p_ph = PH_TURN;
        n_t = PH_C;
        p_x = last_x;
      end else begin
        p_ph = again ? PH_TURN : PH_A;
        n_t = PH_A;
        p_y = e_y + 1'b1;
      end
      PH_TURN: p_ph = t_ph == PH_R && repeat_pair ? PH_A : t_ph;
      PH_C:
      if (e_x == '0) p_ph = PH_D;
      else p_x = e_x - 1'b1;
      PH_D:
      if (e_x != last_x) p_x = e_x + 1'b1;
      else begin
        p_ph = PH_TURN;
        if (e_y != '0) begin
          n_t = PH_C;
          p_x = last_x;
          p_y = e_y - 1'b1;
        end else begin
          n_t = PH_R;  // the turnaround decides: R, or A when the pair is repeated
          p_x = '0;
        end
      end
      PH_R:
      if (e_x != last_x) p_x = e_x + 1'b1;
      else if (e_y != last_y) begin
        p_x = '0;
        p_y = e_y + 1'b1;
      end else begin
        p_ph = PH_A;
        p_x = '0;
        p_y = '0;
      end
      default: begin  // PH_IDLE
        p_ph = PH_A;
        p_x = '0;
        p_y = '0;
      end
    endcase
  end

  wire e_a = e_ph == PH_A, e_b = e_ph == PH_B, e_c = e_ph == PH_C, e_d = e_ph == PH_D;
  wire e_r = e_ph == PH_R;
  wire takes_input = e_a && !again;
  assign in_ready = takes_input;
  wire en = (takes_input ? in_valid : 1'b1) && !(e_r && out_valid && !out_ready);

  // ---- line buffer: simple dual port, registered read
  logic [XB-1:0] lb_raddr;
  logic [DW-1:0] lb_rdata;
  always_comb begin
    case (p_ph)
      PH_A: lb_raddr = p_x + 1'b1;  // NE of the step
      PH_C: lb_raddr = p_x - 1'b1;  // SW of the step
      default: lb_raddr = p_x;      // B, D: the word the sub-pass walks back over
    endcase
  end
  logic [DW-1:0] res;
  vedm_line_ram #(.AW(XB), .DW(DW)) line_ram (
      .clk(clk), .re(en), .raddr(lb_raddr), .rdata(lb_rdata),
      .we(en && !e_ph[2]), .waddr(e_x), .wdata(res));

  // ---- frame store: single port, registered read; B and D write it, A (from the second
  // pair on), C and R read it. The read of a step is issued by P, so P must not be a reading
  // phase while E writes: the turnaround steps see to that.
  logic [DW-1:0] fs_rdata;
  wire fs_we = e_b || e_d;
  wire fs_read = p_ph == PH_C || p_ph == PH_R || (p_ph == PH_A && (again || e_ph == PH_TURN));
  vedm_frame_ram #(.AW(XB + YB), .DW(DW)) frame_ram (
      .clk(clk), .ce(en && (fs_we || fs_read)), .we(fs_we),
      .addr(fs_we ? {e_y, e_x} : {p_y, p_x}), .wdata(res), .rdata(fs_rdata));

  // ---- stage E datapath
  logic [DW-1:0] carry, wn0, wn1;  // carried result; window: the other row at x, x-+1
  logic [NB-1:0] carry_n2;

  logic [DW-1:0] cur;
  always_comb begin
    case (e_ph)
      PH_A: cur = again ? fs_rdata : (in_class[1] ? {ZERO, ZERO} : (in_class[0] ? OPEN : CLOSED));
      PH_B: cur = e_x == last_x ? carry : lb_rdata;
      PH_C: cur = fs_rdata;
      default: cur = e_x == '0 ? carry : lb_rdata;
    endcase
  end
  wire cur_has = has_vector(cur);
  wire [NB-1:0] cur_n2 = norm2(cur[DW-1:CW], cur[CW-1:0]);

  // The three window candidates, in the core's order: NW, N, NE (A) or SW, S, SE (C).
  wire other_row = (e_a && e_y != '0) || (e_c && e_y != last_y);
  wire signed [1:0] oy = e_a ? -2'sd1 : 2'sd1;
  logic [DW-1:0] k[3];
  logic k_ok[3];
  always_comb begin
    k[0] = e_a ? shifted(wn1, -2'sd1, oy) : shifted(lb_rdata, -2'sd1, oy);
    k[1] = shifted(wn0, 2'sd0, oy);
    k[2] = e_a ? shifted(lb_rdata, 2'sd1, oy) : shifted(wn1, 2'sd1, oy);
    k_ok[0] = other_row && e_x != '0 && has_vector(e_a ? wn1 : lb_rdata);
    k_ok[1] = other_row && has_vector(wn0);
    k_ok[2] = other_row && e_x != last_x && has_vector(e_a ? lb_rdata : wn1);
  end

  // u = the first of the three with the smallest norm; m = first of (current, u).
  logic [DW-1:0] u, m;
  logic [NB-1:0] u_n2, m_n2, k_n2[3];
  logic u_has, m_has, m_is_u;
  always_comb begin
    for (int i = 0; i < 3; i++) k_n2[i] = norm2(k[i][DW-1:CW], k[i][CW-1:0]);
    u = k[0];
    u_n2 = k_n2[0];
    u_has = k_ok[0];
    for (int i = 1; i < 3; i++)
      if (k_ok[i] && (!u_has || k_n2[i] < u_n2)) begin
        u = k[i];
        u_n2 = k_n2[i];
        u_has = 1'b1;
      end
    m_is_u = u_has && (!cur_has || u_n2 < cur_n2);
    m = m_is_u ? u : cur;
    m_n2 = m_is_u ? u_n2 : cur_n2;
    m_has = cur_has || u_has;
  end

  // The carried candidate comes between the current word and u: it wins over the current
  // word only when strictly shorter, over u also when equal.
  wire from_west = e_a || e_d;
  wire c_ok = has_vector(carry) && (from_west ? e_x != '0 : e_x != last_x) && !e_ph[2];
  localparam int SB = NB + 2;
  wire signed [SB-1:0] two_dx = SB'($signed(carry[DW-1:CW])) <<< 1;
  /* verilator lint_off UNUSEDSIGNAL */
  wire signed [SB-1:0] c_sum = $signed({2'b00, carry_n2}) + (from_west ? -two_dx : two_dx) + SB'(1);
  wire [NB-1:0] c_n2 = c_sum[NB-1:0];  // the norm of a real vector: no overflow
  /* verilator lint_on UNUSEDSIGNAL */
  wire [DW-1:0] c_vec = shifted(carry, from_west ? -2'sd1 : 2'sd1, 2'sd0);
  wire c_wins = c_ok && (!m_has || (m_is_u ? c_n2 <= m_n2 : c_n2 < m_n2));

  logic [NB-1:0] res_n2;
  always_comb begin
    if (cur == CLOSED) begin
      res = cur;
      res_n2 = cur_n2;
    end else if (c_wins) begin
      res = c_vec;
      res_n2 = c_n2;
    end else if (m_has) begin
      res = m;
      res_n2 = m_n2;
    end else begin
      res = cur;
      res_n2 = cur_n2;
    end
  end

  // ---- the repeat rule: D counts the reached pixels it leaves without a vector, a clock late
  // (d_open), so the count stays off the step's long path; the first pair's A counts the
  // reached pixels (none has a vector yet). The turnaround after the pair decides.
  wire [CB-1:0] missing_total = missing + CB'(d_open);
  wire pair_turn = e_ph == PH_TURN && t_ph == PH_R;
  assign repeat_pair = missing_total != '0 && missing_total != missing_before;

  // ---- state
  always_ff @(posedge clk) begin
    if (rst) begin
      again <= 1'b0;
      t_ph <= PH_C;
      missing <= '0;
      missing_before <= '0;
      d_open <= 1'b0;
    end else if (en) begin
      t_ph <= n_t;
      d_open <= e_d && res == OPEN;
      if (takes_input && cur == OPEN) missing_before <= missing_before + 1'b1;
      if (e_r) missing_before <= '0;
      if (pair_turn) begin
        again <= repeat_pair;
        missing <= '0;
        missing_before <= missing_total;
      end else begin
        missing <= missing_total;
      end
    end
  end

  always_ff @(posedge clk) begin
    if (rst) begin
      e_ph <= PH_IDLE;
      e_x <= '0;
      e_y <= '0;
      carry <= CLOSED;
      carry_n2 <= '0;
      wn0 <= CLOSED;
      wn1 <= CLOSED;
    end else if (en) begin
      e_ph <= p_ph;
      e_x <= p_x;
      e_y <= p_y;
      if (!e_ph[2]) begin
        carry <= res;
        carry_n2 <= res_n2;
      end
      if (e_a || e_c) begin  // slide the window along the other row
        wn1 <= wn0;
        wn0 <= lb_rdata;
      end
      if ((e_b && e_x == '0) || (e_d && e_x == last_x)) wn0 <= res;  // the next row's first neighbour
    end
  end

  always_ff @(posedge clk) begin
    if (rst) out_valid <= 1'b0;
    else begin
      if (out_valid && out_ready) out_valid <= 1'b0;
      if (en && e_r) out_valid <= 1'b1;
    end
    if (en && e_r) begin
      out_dx <= fs_rdata[DW-1:CW];
      out_dy <= has_vector(fs_rdata) ? fs_rdata[CW-1:0] : NONE;
      out_last <= e_y == last_y && e_x == last_x;
    end
  end
endmodule

// Simple dual-port RAM with a registered read (iCE40: SB_RAM40_4K).
/* verilator lint_off DECLFILENAME */
module vedm_line_ram #(
    parameter int AW = 6,
    parameter int DW = 16
) (
    input  logic          clk,
    input  logic          re,
    input  logic [AW-1:0] raddr,
    output logic [DW-1:0] rdata,
    input  logic          we,
    input  logic [AW-1:0] waddr,
    input  logic [DW-1:0] wdata
);
  logic [DW-1:0] mem[1 << AW];
  always_ff @(posedge clk) begin
    if (we) mem[waddr] <= wdata;
    if (re) rdata <= mem[raddr];
  end
endmodule

// Single-port RAM with a registered read (iCE40: SB_SPRAM256KA with synth_ice40 -spram, or
// SB_RAM40_4K blocks).
module vedm_frame_ram #(
    parameter int AW = 12,
    parameter int DW = 16
) (
    input  logic          clk,
    input  logic          ce,
    input  logic          we,
    input  logic [AW-1:0] addr,
    input  logic [DW-1:0] wdata,
    output logic [DW-1:0] rdata
);
  logic [DW-1:0] mem[1 << AW];
  always_ff @(posedge clk) begin
    if (ce) begin
      if (we) mem[addr] <= wdata;
      else rdata <= mem[addr];
    end
  end
endmodule
