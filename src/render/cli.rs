//! `circumnav field`: the command's logic (the binary only parses).
