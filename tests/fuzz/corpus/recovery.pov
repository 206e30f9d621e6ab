sphere { 1 + } box { <1, 2 } cone { , , } #if (1) } #end } ) ] > #end #else
