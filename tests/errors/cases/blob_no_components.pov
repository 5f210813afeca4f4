// a blob needs a component
blob { threshold 0.5 pigment { rgb 1 } }
