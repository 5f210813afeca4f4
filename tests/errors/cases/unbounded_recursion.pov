#version 3.7;
#macro R(N) R(N+1) #end
#declare X = R(0);
