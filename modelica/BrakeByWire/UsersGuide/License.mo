within BrakeByWire.UsersGuide;
class License "License"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<p>The BrakeByWire library is free software under the MIT License (the file LICENSE at the root of the
repository):</p>
<p>Copyright (c) 2026 BrakeByWire contributors</p>
<p>Permission is hereby granted, free of charge, to any person obtaining a copy of this software and associated
documentation files (the \"Software\"), to deal in the Software without restriction, including without limitation
the rights to use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies of the Software, and
to permit persons to whom the Software is furnished to do so, subject to the following conditions:</p>
<p>The above copyright notice and this permission notice shall be included in all copies or substantial portions
of the Software.</p>
<p>THE SOFTWARE IS PROVIDED \"AS IS\", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING BUT NOT LIMITED
TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT,
TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
SOFTWARE.</p>
<p>The library itself contains no third-party code. The FMUs built from it carry CVODE (SUNDIALS, BSD-3-Clause),
musl's math functions (MIT) and the FMI 2.0 headers (BSD-2-Clause) with their licence texts; the repository's
THIRD_PARTY_NOTICES.md lists them.</p>
</html>"));
end License;
