// Synthesis top for a fixed frame size: vedm_stream with cfg_w = W and cfg_h = H, so the
// design fits the 39 I/O pins of an UP5K sg48 (the frame size is then a constant, which lets
// Yosys fold the cfg comparisons: a run-time size costs a little more logic). Step 5's D and L
// stay run-time inputs: a 32-bit register {D, L} shifted in one bit per clock while cfg_shift
// is high (two pins instead of 32).
module vedm_fixed_top #(
    parameter int W     = 64,
    parameter int H     = 64,
    parameter int CW    = 8,
    parameter int BANKS = 1,
    parameter int EDGE  = 0
) (
    input  logic          clk,
    input  logic          rst,
    input  logic          cfg_shift,
    input  logic          cfg_bit,
    input  logic          in_valid,
    output logic          in_ready,
    input  logic [1:0]    in_class,
    output logic          out_valid,
    input  logic          out_ready,
    output logic [CW-1:0] out_dx,
    output logic [CW-1:0] out_dy,
    output logic          out_edge,
    output logic          out_last
);
  logic [31:0] dl;
  always_ff @(posedge clk) if (cfg_shift) dl <= {dl[30:0], cfg_bit};
  vedm_stream #(.W(W), .H(H), .CW(CW), .BANKS(BANKS), .EDGE(EDGE)) core (
      .clk(clk), .rst(rst), .cfg_w(16'(W)), .cfg_h(16'(H)), .cfg_d(dl[31:16]), .cfg_l(dl[15:0]),
      .in_valid(in_valid), .in_ready(in_ready), .in_class(in_class),
      .out_valid(out_valid), .out_ready(out_ready), .out_dx(out_dx), .out_dy(out_dy),
      .out_edge(out_edge), .out_last(out_last));
endmodule
