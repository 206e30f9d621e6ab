/* outer /* nested */ still a comment */ sphere { 0, 1 } // line
/**/ /* * / */ box { -1, 1 } /* /* /* */ */ */
