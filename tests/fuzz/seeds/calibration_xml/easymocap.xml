<?xml version="1.0"?>
<opencv_storage>
<names>
  "1"</names>
<K_1 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    1000. 0. 320. 0. 1000. 240. 0. 0. 1.</data></K_1>
<dist_1 type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    0.1 -0.01 0. 0. 0.001</data></dist_1>
<W_1>640</W_1>
<H_1>480</H_1>
<Rot_1 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    1. 0. 0. 0. 1. 0. 0. 0. 1.</data></Rot_1>
<T_1 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>
    0.1 0.2 3.</data></T_1>
</opencv_storage>
