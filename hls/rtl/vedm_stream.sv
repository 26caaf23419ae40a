// Step 4 (Danielsson's vector distance map) as a streaming circuit: the architecture of the
// HLS kernel (hls/include/topogrid_hls/vedm_hls.h), written by hand for Yosys and Verilator.
//
// Stream in : one 2-bit class per pixel of a cfg_w x cfg_h frame, rows top to bottom, each
//             left to right (bit 0 reached, bit 1 seed: the core's flag values).
// Stream out: (dx, dy) per pixel, in the same order; NONE where the pixel has no vector.
//             out_last marks the frame's last pixel. Both are valid/ready.
// cfg_w, cfg_h: the size of the frame being input. They are sampled when the circuit starts a
// frame, which it does once the previous frame's passes are done and the frame's first pixel is
// offered (in_valid); hold them with the frame's pixels. The read-out keeps its own copy, so
// the next frame's size may differ.
//
// Per row, four sub-passes, one pixel per clock each (the order of core/skeleton/src/vedm.cpp):
//   A  forward, left to right: W (carried), NW, N, NE  - the input stream (first pair) or
//                                                        the frame store gives the word
//   B  forward, right to left: E (carried)             - writes the frame store
//   C  backward, right to left: E (carried), SW, S, SE - reads the frame store
//   D  backward, left to right: W (carried)            - writes the frame store back and
//                                                        counts reached pixels without a vector
// The pair of passes is repeated while it leaves a reached pixel without a vector and gave one
// its first vector (the core's rule). Then the frame goes to the read-out engine (R), which
// streams its frame store out, one pixel per clock, while the passes go on with the next frame
// in the other frame store when BANKS = 2 (ping-pong); with BANKS = 1 the next frame waits for
// the read-out.
//
// Pipeline of the passes: S (the sequencer: issues the line buffer and frame store reads of a
// step), P1 (RAM data: window candidates and their norms), P2 (the window's best; the norm of
// the current word), P3 (best of window and current word; B and D read their current word
// here), E (the loop-carried step: the carried neighbour against the precomputed best). A step
// that needs a result of the step just before it in another sub-pass waits in bubbles: 3
// before each forward row after the first (A's N is B's last result), 4 before each backward
// row and before a repeated forward row (the frame store is single-port: its reads are issued
// in S, four clocks before E writes), 7 after the pair (the repeat rule's count).
//
// One line buffer of W words serves all four sub-passes in place (a sub-pass holds the other
// row's words x-1..x+1 in a window of two registers plus the RAM output, and overwrites word
// x with its own result); it also buffers the row that B and D walk back over. Each word holds
// its squared norm as well, so the window candidates' norms are sums, not products.
//
// The loop-carried path (E) is two comparators of the carried candidate's norm (against the
// window's best and the current word), the choice, and a mux: the carried candidate's vector,
// norm and norm increment for the next step are all registers, their updates (an add of
// +-1, of the increment and of 2) computed beside the comparators.
//
// Word = {dx, dy}. dx == NONE: no vector; then dy == 0 means "reached, may still get one" and
// dy == NONE "not reached, never updated". Seeds hold (0, 0), which nothing can replace.
module vedm_stream #(
    parameter int W     = 64,  // widest frame (a power of two, at most 2**(CW-1))
    parameter int H     = 64,  // tallest frame (a power of two, at most 2**(CW-1))
    parameter int CW    = 8,   // bits of dx and dy
    parameter int BANKS = 1,   // frame stores: 2 = ping-pong between passes and read-out
    parameter int EDGE  = 0    // 1: the read-out applies step 5 (hls/rtl/edge_readout.sv)
) (
    input  logic          clk,
    input  logic          rst,        // synchronous, active high
    input  logic [15:0]   cfg_w,      // 1 .. W
    input  logic [15:0]   cfg_h,      // 1 .. H
    input  logic [15:0]   cfg_d,      // step 5 (EDGE = 1): robot radius D in half pixels, 2 ..
    input  logic [15:0]   cfg_l,      // step 5: Extended GVG distance L in half pixels, 0 = off
    input  logic          in_valid,
    output logic          in_ready,
    input  logic [1:0]    in_class,
    output logic          out_valid,
    input  logic          out_ready,
    output logic [CW-1:0] out_dx,
    output logic [CW-1:0] out_dy,
    output logic          out_edge,   // step 5's flag (EDGE = 1; else 0)
    output logic          out_last
);
  localparam int XB = $clog2(W);
  localparam int YB = $clog2(H);
  localparam int DW = 2 * CW;   // a word
  localparam int NB = 2 * CW;   // a squared norm: at most 2 * (2**(CW-1) - 1)**2
  localparam int SB = NB + 2;   // signed arithmetic on norms
  localparam int LW = DW + NB;  // a line buffer word: the vector and its squared norm
  localparam int AW = XB + YB;
  localparam logic [CW-1:0] NONE = {1'b1, {(CW - 1) {1'b0}}};
  localparam logic [CW-1:0] ZERO = '0;
  localparam logic [DW-1:0] CLOSED = {NONE, NONE};
  localparam logic [DW-1:0] OPEN = {NONE, ZERO};

  // Phase of a step. Bit 2: a bubble (no vector work, no RAM access).
  localparam logic [2:0] PH_A = 3'd0, PH_B = 3'd1, PH_C = 3'd2, PH_D = 3'd3, PH_NOP = 3'd4;

  initial begin
    if ((1 << XB) != W || (1 << YB) != H || W < 2 || H < 2) $error("W and H must be powers of two >= 2");
    if (W > (1 << (CW - 1)) || H > (1 << (CW - 1))) $error("vectors of a W x H frame do not fit in CW bits");
    if (BANKS != 1 && BANKS != 2) $error("BANKS must be 1 or 2");
  end

  function automatic [NB-1:0] square2(input logic signed [CW-1:0] a, input logic signed [CW-1:0] b);
    logic signed [NB-1:0] a2, b2;
    a2 = NB'(a) * NB'(a);
    b2 = NB'(b) * NB'(b);
    square2 = NB'(a2 + b2);
  endfunction

  /* verilator lint_off UNUSEDSIGNAL */  // dy is the open/closed tag when dx is NONE
  function automatic logic has_vector(input logic [DW-1:0] v);
    has_vector = v[DW-1:CW] != NONE;
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // v + (ox, oy)
  function automatic [DW-1:0] shifted(input logic [DW-1:0] v, input logic signed [1:0] ox,
                                      input logic signed [1:0] oy);
    shifted = {CW'($signed(v[DW-1:CW]) + CW'(ox)), CW'($signed(v[CW-1:0]) + CW'(oy))};
  endfunction

  // |v + (ox, oy)|^2 from |v|^2 = n: n + 2 (ox dx + oy dy) + ox^2 + oy^2 (exact for a real vector).
  /* verilator lint_off UNUSEDSIGNAL */
  function automatic [NB-1:0] shifted_norm(input logic [LW-1:0] wn, input logic signed [1:0] ox,
                                           input logic signed [1:0] oy);
    logic signed [SB-1:0] dx, dy, n, t;
    dx = {{(SB - CW) {wn[LW-1]}}, wn[LW-1:LW-CW]};
    dy = {{(SB - CW) {wn[LW-CW-1]}}, wn[LW-CW-1:NB]};
    n = $signed({2'b00, wn[NB-1:0]});
    t = oy > 0 ? dy : -dy;
    if (ox > 0) t = t + dx;
    else if (ox < 0) t = t - dx;
    t = n + (t <<< 1) + (ox == 2'sd0 ? 1 : 2);
    shifted_norm = t[NB-1:0];
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // ---- step descriptors: {phase, again, x == 0, x == last, y == 0, y == last, x, y}
  localparam int TW = 3 + 5 + XB + YB;
  localparam int F_AG = TW - 4, F_X0 = TW - 5, F_XL = TW - 6, F_Y0 = TW - 7, F_YL = TW - 8;  // flag bits
  /* verilator lint_off UNUSEDSIGNAL */  // each takes one field of a descriptor
  function automatic [2:0] st_ph(input logic [TW-1:0] s);
    st_ph = s[TW-1:TW-3];
  endfunction
  function automatic [XB-1:0] st_x(input logic [TW-1:0] s);
    st_x = s[XB+YB-1:YB];
  endfunction
  function automatic [YB-1:0] st_y(input logic [TW-1:0] s);
    st_y = s[YB-1:0];
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // ======================================================================================
  // S: the sequencer
  localparam logic [1:0] M_RUN = 2'd0, M_BUB = 2'd1, M_HAND = 2'd2, M_WAIT = 2'd3;
  localparam logic [1:0] TO_A = 2'd0, TO_C = 2'd1, TO_DEC = 2'd2;
  logic [1:0] q_mode, q_to;
  logic [2:0] q_ph, q_bub;
  logic [XB-1:0] q_x, f_lx;
  logic [YB-1:0] q_y, f_ly;
  logic [15:0] f_d, f_l;  // the frame's D and L, sampled with its size
  logic q_ag;
  logic pb;  // the bank of the passes

  // the read-out engine's state the sequencer looks at
  logic r_busy, r_bank;

  logic en;  // the passes advance
  localparam int CB = XB + YB + 1;  // a pixel count, 0 .. W*H
  logic [CB-1:0] missing, missing_before;
  logic d_was_d, d_open, repeat_q;
  wire [CB-1:0] missing_total = missing + CB'(d_open);
  wire repeat_pair = missing_total != '0 && missing_total != missing_before;
  wire can_start = BANKS == 2 ? !(r_busy && r_bank == pb) : !r_busy;
  wire s_start = q_mode == M_WAIT && can_start && in_valid;
  wire s_decide = q_mode == M_BUB && q_bub == 3'd1 && q_to == TO_DEC;  // uses repeat_q
  wire s_handoff = q_mode == M_HAND && !r_busy;
  wire [2:0] s_ph = q_mode == M_RUN ? q_ph : PH_NOP;
  wire [TW-1:0] s_st = {s_ph, q_ag, q_x == '0, q_x == f_lx, q_y == '0, q_y == f_ly, q_x, q_y};

  always_ff @(posedge clk) begin
    if (rst) begin
      q_mode <= M_WAIT;
      q_ph <= PH_A;
      q_to <= TO_A;
      q_bub <= '0;
      q_x <= '0;
      q_y <= '0;
      q_ag <= 1'b0;
      f_lx <= '0;
      f_ly <= '0;
      pb <= 1'b0;
    end else if (en) begin
      case (q_mode)
        M_RUN:
        case (q_ph)
          PH_A:
          if (q_x == f_lx) q_ph <= PH_B;
          else q_x <= q_x + 1'b1;
          PH_B:
          if (q_x != '0) q_x <= q_x - 1'b1;
          else begin
            q_mode <= M_BUB;
            if (q_y != f_ly) begin
              q_bub <= q_ag ? 3'd4 : 3'd3;
              q_to <= TO_A;
              q_y <= q_y + 1'b1;
            end else begin
              q_bub <= 3'd4;
              q_to <= TO_C;
              q_x <= f_lx;
            end
          end
          PH_C:
          if (q_x == '0) q_ph <= PH_D;
          else q_x <= q_x - 1'b1;
          default:  // PH_D
          if (q_x != f_lx) q_x <= q_x + 1'b1;
          else begin
            q_mode <= M_BUB;
            if (q_y != '0) begin
              q_bub <= 3'd4;
              q_to <= TO_C;
              q_x <= f_lx;
              q_y <= q_y - 1'b1;
            end else begin
              // S runs 4 steps ahead of E, d_open counts two clocks late and repeat_q is
              // registered: the pair's last count is in repeat_q when S holds the 7th bubble
              q_bub <= 3'd7;
              q_to <= TO_DEC;
              q_x <= '0;
            end
          end
        endcase
        M_BUB:
        if (q_bub != 3'd1) q_bub <= q_bub - 1'b1;
        else if (q_to == TO_DEC) begin
          if (repeat_q) begin
            q_mode <= M_RUN;
            q_ph <= PH_A;
            q_ag <= 1'b1;
          end else begin
            q_mode <= M_HAND;
          end
        end else begin
          q_mode <= M_RUN;
          q_ph <= q_to == TO_A ? PH_A : PH_C;
        end
        M_HAND:
        if (!r_busy) begin
          q_mode <= M_WAIT;
          if (BANKS == 2) pb <= !pb;
        end
        default:  // M_WAIT
        if (s_start) begin
          q_mode <= M_RUN;
          q_ph <= PH_A;
          q_ag <= 1'b0;
          q_x <= '0;
          q_y <= '0;
          f_lx <= XB'(cfg_w - 16'd1);
          f_ly <= YB'(cfg_h - 16'd1);
          f_d <= cfg_d;
          f_l <= cfg_l;
        end
      endcase
    end
  end

  // ======================================================================================
  // pipeline registers
  logic [TW-1:0] p1_st, p2_st, p3_st, e_st;
  wire [2:0] p1_ph = st_ph(p1_st), p2_ph = st_ph(p2_st), p3_ph = st_ph(p3_st), e_ph = st_ph(e_st);
  wire p1_take = p1_ph == PH_A && !p1_st[F_AG];  // P1 takes a pixel from the input
  assign in_ready = p1_take;
  assign en = !p1_take || in_valid;

  // ---- line buffer (simple dual port, registered read): A and C read their window's next
  // word in S, B and D their current word in P2 (never in the same clock: the bubbles)
  wire p2_bd = p2_ph == PH_B || p2_ph == PH_D;
  logic [XB-1:0] lb_raddr;
  always_comb begin
    if (p2_bd) lb_raddr = st_x(p2_st);
    else if (s_ph == PH_A) lb_raddr = q_x + 1'b1;  // NE
    else lb_raddr = q_x - 1'b1;  // SW
  end
  logic [LW-1:0] lb_rdata, lb_wdata;
  logic lb_we;
  vedm_line_ram #(.AW(XB), .DW(LW)) line_ram (
      .clk(clk), .re(en), .raddr(lb_raddr), .rdata(lb_rdata),
      .we(lb_we), .waddr(st_x(e_st)), .wdata(lb_wdata));

  // ---- frame store port of the passes: reads in S (C; A from the second pair on), writes in E
  wire fs_re = s_ph == PH_C || (s_ph == PH_A && q_ag);
  wire fs_we = e_ph == PH_B || e_ph == PH_D;
  logic [DW-1:0] res;
  logic [DW-1:0] fs_rdata;  // the passes' read data (bank pb)

  // ======================================================================================
  // P1: window candidates
  logic [LW-1:0] w0, w1;      // the other row's words at x and x-1 (A) or x+1 (C)
  logic [DW-1:0] rr;          // E's last result
  logic [NB-1:0] rn;          // its squared norm
  wire p1_a = p1_ph == PH_A, p1_c = p1_ph == PH_C;
  wire p1_first = p1_a ? p1_st[F_X0] : p1_st[F_XL];
  wire [LW-1:0] p1_n = p1_first ? {rr, rn} : w0;  // N (A) or S (C); at a row's first step E's result
  wire [LW-1:0] p1_kw0 = p1_a ? w1 : lb_rdata;    // NW or SW
  wire [LW-1:0] p1_kw2 = p1_a ? lb_rdata : w1;    // NE or SE
  wire p1_other = p1_a ? !p1_st[F_Y0] : p1_c && !p1_st[F_YL];
  wire signed [1:0] p1_oy = p1_a ? -2'sd1 : 2'sd1;
  logic [DW-1:0] p2_k[3], p2_cur;
  logic [NB-1:0] p2_kn[3];
  logic p2_ok[3];
  always_ff @(posedge clk) begin
    if (rst) begin
      p1_st <= {PH_NOP, {(TW - 3) {1'b0}}};
      p2_st <= {PH_NOP, {(TW - 3) {1'b0}}};
      w0 <= {CLOSED, {NB{1'b0}}};
      w1 <= {CLOSED, {NB{1'b0}}};
    end else if (en) begin
      p1_st <= s_st;
      p2_st <= p1_st;
      p2_k[0] <= shifted(p1_kw0[LW-1:NB], -2'sd1, p1_oy);
      p2_k[1] <= shifted(p1_n[LW-1:NB], 2'sd0, p1_oy);
      p2_k[2] <= shifted(p1_kw2[LW-1:NB], 2'sd1, p1_oy);
      p2_kn[0] <= shifted_norm(p1_kw0, -2'sd1, p1_oy);
      p2_kn[1] <= shifted_norm(p1_n, 2'sd0, p1_oy);
      p2_kn[2] <= shifted_norm(p1_kw2, 2'sd1, p1_oy);
      p2_ok[0] <= p1_other && !p1_st[F_X0] && has_vector(p1_kw0[LW-1:NB]);
      p2_ok[1] <= p1_other && has_vector(p1_n[LW-1:NB]);
      p2_ok[2] <= p1_other && !p1_st[F_XL] && has_vector(p1_kw2[LW-1:NB]);
      if (p1_a && !p1_st[F_AG])
        p2_cur <= in_class[1] ? {ZERO, ZERO} : (in_class[0] ? OPEN : CLOSED);
      else p2_cur <= fs_rdata;
      if (p1_a || p1_c) begin  // slide the window along the other row
        w1 <= p1_n;
        w0 <= lb_rdata;
      end
    end
  end

  // ======================================================================================
  // P2: the window's best u (the first of the three with the smallest norm), the current
  // word's norm
  wire l10 = p2_kn[1] < p2_kn[0], l20 = p2_kn[2] < p2_kn[0], l21 = p2_kn[2] < p2_kn[1];
  wire pick1 = p2_ok[1] && (!p2_ok[0] || l10);
  wire pick2 = p2_ok[2] && (!(p2_ok[0] || p2_ok[1]) || (pick1 ? l21 : l20));
  logic [DW-1:0] p3_u, p3_cur;
  logic [NB-1:0] p3_un, p3_curn;
  logic p3_uh;
  always_ff @(posedge clk) begin
    if (rst) begin
      p3_st <= {PH_NOP, {(TW - 3) {1'b0}}};
    end else if (en) begin
      p3_st <= p2_st;
      p3_u <= pick2 ? p2_k[2] : pick1 ? p2_k[1] : p2_k[0];
      p3_un <= pick2 ? p2_kn[2] : pick1 ? p2_kn[1] : p2_kn[0];
      p3_uh <= p2_ok[0] || p2_ok[1] || p2_ok[2];
      p3_cur <= p2_cur;
      p3_curn <= square2(p2_cur[DW-1:CW], p2_cur[CW-1:0]);
    end
  end

  // ======================================================================================
  // P3: the current word (B and D: from the line buffer, with its norm), the choice between
  // it and u, and for each of the two what the carried candidate becomes if it is chosen
  wire p3_bd = p3_ph == PH_B || p3_ph == PH_D;
  wire [DW-1:0] p3_c = p3_bd ? lb_rdata[LW-1:NB] : p3_cur;
  wire [NB-1:0] p3_cn = p3_bd ? lb_rdata[NB-1:0] : p3_curn;
  wire p3_east = p3_ph == PH_B || p3_ph == PH_C;  // the carried neighbour is E (else W)
  wire p3_ch = has_vector(p3_c);
  // The next carried candidate from v (norm n): v + (s, 0), norm n + 2 s dx + 1, increment 2 s dx + 3.
  function automatic [DW-1:0] next_vec(input logic [DW-1:0] v, input logic east);
    next_vec = shifted(v, east ? 2'sd1 : -2'sd1, 2'sd0);
  endfunction
  /* verilator lint_off UNUSEDSIGNAL */  // dx only
  function automatic [SB-1:0] two_s_dx(input logic [DW-1:0] v, input logic east);
    logic signed [SB-1:0] d;
    d = {{(SB - CW - 1) {v[DW-1]}}, v[DW-1:CW], 1'b0};
    two_s_dx = east ? d : -d;
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */
  logic [DW-1:0] e_cur, e_u, e_cur_sh, e_u_sh;
  logic [NB-1:0] e_curn, e_un, e_cur_cn, e_u_cn;
  logic [SB-1:0] e_cur_ci, e_u_ci;
  logic e_ch, e_cclosed, e_uh, e_mu, e_cpos, e_pass, e_east;
  always_ff @(posedge clk) begin
    if (rst) begin
      e_st <= {PH_NOP, {(TW - 3) {1'b0}}};
    end else if (en) begin
      e_st <= p3_st;
      e_cur <= p3_c;
      e_curn <= p3_cn;
      e_ch <= p3_ch;
      e_cclosed <= p3_c == CLOSED;
      e_u <= p3_u;
      e_un <= p3_un;
      e_uh <= p3_uh;
      e_mu <= p3_uh && (!p3_ch || p3_un < p3_cn);
      e_cur_sh <= next_vec(p3_c, p3_east);
      e_u_sh <= next_vec(p3_u, p3_east);
      e_cur_cn <= NB'(SB'(p3_cn) + two_s_dx(p3_c, p3_east) + SB'(1));
      e_u_cn <= NB'(SB'(p3_un) + two_s_dx(p3_u, p3_east) + SB'(1));
      e_cur_ci <= two_s_dx(p3_c, p3_east) + SB'(3);
      e_u_ci <= two_s_dx(p3_u, p3_east) + SB'(3);
      e_cpos <= p3_east ? !p3_st[F_XL] : !p3_st[F_X0];
      e_pass <= (p3_ph == PH_B && p3_st[F_XL]) || (p3_ph == PH_D && p3_st[F_X0]);
      e_east <= p3_east;
    end
  end

  // ======================================================================================
  // E: the loop-carried step. cv: the carried candidate (E's last result moved by one pixel),
  // cn its norm, ci what cn grows by if cv is chosen and moved again; cv_ok: cv exists.
  logic [DW-1:0] cv;
  logic [NB-1:0] cn;
  logic [SB-1:0] ci;
  logic cv_ok;
  wire e_real = !e_ph[2];
  // The choice: the carried candidate (c_wins) or what the step gives without it (alt), which
  // is computed from registers beside the comparators; so the loop is comparators, c_wins, mux.
  wire le_u = cn <= e_un, lt_cur = cn < e_curn;
  wire c_wins = cv_ok && e_cpos && !e_pass && !e_cclosed && (e_mu ? le_u : (!e_ch || lt_cur));
  wire m_has = e_ch || e_uh;
  logic [DW-1:0] alt, alt_cv;
  logic [NB-1:0] alt_cn, alt_rn;
  logic [SB-1:0] alt_ci;
  logic alt_ok;
  always_comb begin
    alt = e_cur;
    alt_rn = e_curn;
    alt_cv = e_cur_sh;
    alt_cn = e_cur_cn;
    alt_ci = e_cur_ci;
    alt_ok = 1'b0;
    if (e_pass) begin  // the first step of B or D: the pixel keeps its value; turn around
      alt = rr;
      alt_rn = rn;
      alt_cv = next_vec(rr, e_east);
      alt_cn = NB'(SB'(rn) + two_s_dx(rr, e_east) + SB'(1));
      alt_ci = two_s_dx(rr, e_east) + SB'(3);
      alt_ok = has_vector(rr);
    end else if (!e_cclosed && m_has) begin
      alt = e_mu ? e_u : e_cur;
      alt_rn = e_mu ? e_un : e_curn;
      alt_cv = e_mu ? e_u_sh : e_cur_sh;
      alt_cn = e_mu ? e_u_cn : e_cur_cn;
      alt_ci = e_mu ? e_u_ci : e_cur_ci;
      alt_ok = 1'b1;
    end
  end
  wire [DW-1:0] cv_n = c_wins ? next_vec(cv, e_east) : alt_cv;
  wire [NB-1:0] cn_n = c_wins ? NB'(SB'(cn) + ci) : alt_cn;
  wire [NB-1:0] rn_n = c_wins ? cn : alt_rn;
  wire [SB-1:0] ci_n = c_wins ? ci + SB'(2) : alt_ci;
  wire cv_ok_n = c_wins || alt_ok;
  assign res = c_wins ? cv : alt;
  assign lb_we = en && e_real;
  assign lb_wdata = {res, rn_n};

  always_ff @(posedge clk) begin
    if (rst) begin
      rr <= CLOSED;
      rn <= '0;
      cv <= CLOSED;
      cn <= '0;
      ci <= '0;
      cv_ok <= 1'b0;
    end else if (en && e_real) begin
      rr <= res;
      rn <= rn_n;
      cv <= cv_n;
      cn <= cn_n;
      ci <= ci_n;
      cv_ok <= cv_ok_n;
    end
  end

  // ---- the repeat rule: D counts the reached pixels it leaves without a vector, two clocks
  // late (d_open, from rr); the first pair's A counts the reached pixels (none has a vector
  // yet), in P1. The sequencer decides after the pair's last D step has been counted (its 7
  // bubbles), on the registered repeat_q.
  always_ff @(posedge clk) begin
    if (rst) begin
      missing <= '0;
      missing_before <= '0;
      d_was_d <= 1'b0;
      d_open <= 1'b0;
      repeat_q <= 1'b0;
    end else if (en) begin
      d_was_d <= e_ph == PH_D;
      d_open <= d_was_d && rr == OPEN;
      repeat_q <= repeat_pair;
      if (s_start) missing_before <= '0;
      else if (p1_take && in_class == 2'b01) missing_before <= missing_before + 1'b1;
      if (s_decide) begin
        missing <= '0;
        missing_before <= missing_total;
      end else begin
        missing <= missing_total;
      end
    end
  end

`ifdef VEDM_DEBUG
  always_ff @(posedge clk) if (en && s_decide) $display("decide total %0d before %0d repeat %0d pb %0d", missing_total, missing_before, repeat_pair, pb);
  always_ff @(posedge clk) if (en && s_start) $display("start %0d x %0d pb %0d rbusy %0d rbank %0d", cfg_w, cfg_h, pb, r_busy, r_bank);
  always_ff @(posedge clk) if (en && s_handoff) $display("handoff pb %0d", pb);
  always_ff @(posedge clk) if (en && e_real) $display("E %0d %0d %0d %h cwin %0d pass %0d mu %0d cv %h", e_ph, st_x(e_st), st_y(e_st), res, c_wins, e_pass, e_mu, cv);
`endif
  // ======================================================================================
  // R: the read-out engine, started by the sequencer on the bank the passes just finished.
  logic r_fs_ce;
  logic [AW-1:0] r_fs_addr;
  logic [DW-1:0] r_rdata;
  if (EDGE == 0) begin : g_plain
    // Reads the bank in raster order into a 4-word FIFO that feeds the output.
    logic [XB-1:0] r_x, r_lx;
    logic [YB-1:0] r_y, r_ly;
    logic r_inflight, r_inflight_last;
    logic [2:0] r_count;
    logic [DW:0] r_out;
    vedm_out_fifo #(.DW(DW + 1)) fifo (
        .clk(clk), .rst(rst), .push(r_inflight), .wdata({r_inflight_last, r_rdata}),
        .pop(out_valid && out_ready), .count(r_count), .head(r_out));
    wire r_issue = r_busy && (r_count + {2'b00, r_inflight}) <= 3'd2;
    wire r_last = r_x == r_lx && r_y == r_ly;
    assign r_fs_ce = r_issue;
    assign r_fs_addr = {r_y, r_x};
    always_ff @(posedge clk) begin
      if (rst) begin
        r_busy <= 1'b0;
        r_inflight <= 1'b0;
      end else begin
        if (en && s_handoff) begin
          r_busy <= 1'b1;
          r_x <= '0;
          r_y <= '0;
          r_lx <= f_lx;
          r_ly <= f_ly;
        end else if (r_issue) begin
          {r_y, r_x} <= r_x == r_lx ? {r_y + 1'b1, {$bits(r_x){1'b0}}} : {r_y, r_x + 1'b1};  // raster order
          if (r_last) r_busy <= 1'b0;
        end
        r_inflight <= r_issue;
        r_inflight_last <= r_last;
      end
    end
    assign out_valid = r_count != '0;
    assign out_dx = r_out[DW-1:CW];
    assign out_dy = has_vector(r_out[DW-1:0]) ? r_out[CW-1:0] : NONE;
    assign out_edge = 1'b0;
    assign out_last = r_out[DW];
    /* verilator lint_off UNUSEDSIGNAL */
    wire unused_edge_cfg = ^{f_d, f_l};
    /* verilator lint_on UNUSEDSIGNAL */
  end else begin : g_edge
    vedm_edge_readout #(.W(W), .H(H), .CW(CW)) readout (
        .clk(clk), .rst(rst), .start(en && s_handoff), .start_lx(f_lx), .start_ly(f_ly),
        .start_d(f_d), .start_l(f_l), .busy(r_busy), .fs_ce(r_fs_ce), .fs_addr(r_fs_addr),
        .fs_rdata(r_rdata), .out_valid(out_valid), .out_ready(out_ready), .out_dx(out_dx),
        .out_dy(out_dy), .out_edge(out_edge), .out_last(out_last));
  end
  always_ff @(posedge clk) begin
    if (rst) r_bank <= 1'b0;
    else if (en && s_handoff) r_bank <= pb;
  end

  // ======================================================================================
  // frame stores: single port, registered read. A bank is the read-out's while it reads it,
  // else the passes'.
  logic [DW-1:0] bank_rdata[BANKS];
  for (genvar b = 0; b < BANKS; b++) begin : g_bank
    wire r_use = r_fs_ce && r_bank == 1'(b);
    wire p_use = en && pb == 1'(b) && (fs_we || fs_re);
    vedm_frame_ram #(.AW(AW), .DW(DW)) frame_ram (
        .clk(clk), .ce(r_use || p_use), .we(!r_use && fs_we),
        .addr(r_use ? r_fs_addr : fs_we ? {st_y(e_st), st_x(e_st)} : {q_y, q_x}),
        .wdata(res), .rdata(bank_rdata[b]));
  end
  if (BANKS == 2) begin : g_two
    logic pass_bank_q, r_rd_bank;  // the bank each side's read data comes from
    always_ff @(posedge clk) begin
      if (en) pass_bank_q <= pb;
      r_rd_bank <= r_bank;
    end
    assign fs_rdata = pass_bank_q ? bank_rdata[1] : bank_rdata[0];
    assign r_rdata = r_rd_bank ? bank_rdata[1] : bank_rdata[0];
  end else begin : g_one
    assign fs_rdata = bank_rdata[0];
    assign r_rdata = bank_rdata[0];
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

// A 4-word FIFO: the output of a read-out engine. count: words held; head: the oldest.
module vedm_out_fifo #(
    parameter int DW = 17
) (
    input  logic          clk,
    input  logic          rst,
    input  logic          push,
    input  logic [DW-1:0] wdata,
    input  logic          pop,
    output logic [2:0]    count,
    output logic [DW-1:0] head
);
  logic [DW-1:0] mem[4];
  logic [1:0] rd, wr;
  always_ff @(posedge clk) begin
    if (rst) begin
      count <= '0;
      rd <= '0;
      wr <= '0;
    end else begin
      if (push) begin
        mem[wr] <= wdata;
        wr <= wr + 1'b1;
      end
      if (pop) rd <= rd + 1'b1;
      count <= count + {2'b00, push} - {2'b00, pop};
    end
  end
  assign head = mem[rd];
endmodule
