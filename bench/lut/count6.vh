// The number of set bits of a 6-bit vector, for the signaling steps in this directory (included
// inside their modules).
function automatic [2:0] count6(input [5:0] v);
  integer k;
  begin
    count6 = 3'd0;
    for (k = 0; k < 6; k = k + 1) count6 = count6 + {2'b00, v[k]};
  end
endfunction
