package BadStructural "Balanced in count, but two equations fix a and none fixes b"
  model Broken
    input Real u;
    output Real a;
    output Real b;
  equation
    a = u;
    2*a = 2*u;
  end Broken;
end BadStructural;
