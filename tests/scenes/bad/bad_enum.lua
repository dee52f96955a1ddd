-- expect: piston.wave.theory: expected one of goring, kdv, third, exact, got "gorin"
-- line: 7
flume { length = 2.5, height = 0.6 }
water { depth = 0.2 }
output { until_t = 1 }
piston {
  wave = solitary { height = 0.1, depth = 0.2, theory = "gorin" },
}
