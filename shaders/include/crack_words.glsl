// The image-space crack words (image_space_cracks.frag): 4 x 4 pixels to an R32UI word,
// pixel (i, j) of the word (0..3 each) flagging its crack to the right at bit 2 (4 j + i)
// and its crack above at the next bit, so a row of 4 pixels is one byte.

// The bits of the pixels (i, j) of a word with lo <= (i, j) <= hi; 0 when the range is empty.
uint pixel_mask(ivec2 lo, ivec2 hi) {
    if (lo.x > hi.x || lo.y > hi.y) return 0u;
    uint row = (0xFFu >> uint(2 * (3 - hi.x))) & (0xFFu << uint(2 * lo.x));
    uint mask = 0u;
    for (int j = lo.y; j <= hi.y; ++j) mask |= row << uint(8 * j);
    return mask;
}
